#!/usr/bin/env python3
# Research script, not part of the build or the tests (needs Debian's python3-numpy and python3-scipy).
# Fully nonlinear reflection of a regular wave train at a vertical wall, higher-order spectral method
# (West et al. 1987; Dommermuth & Yue 1987), to estimate what standing wave a steep flume train makes
# in front of a reflecting face. A second-order Stokes train with tanh ends (front 5 m from the wall)
# travels into the closed tank's right wall; gauges at distances from the wall record eta.
#
#   scripts/research/hos_wall_reflection.py --period 0.8 --amplitude 0.0382      # the paper's 2.2 wave
#   scripts/research/hos_wall_reflection.py --period 1.0 --amplitude 0.0485 --tank 40 --gap 10 --train 20 \
#       --incident-distance 6 --duration 34                                       # the 2.3 wave
#
# Prints the incident first harmonic and crest-to-trough range at the incident gauge before the
# reflection reaches it, then per 4-period window the phase-averaged range at each gauge / 2 H_I, and
# the energy and volume drift. Limits (stop 21): the HOS series about z = 0 converges slowly for the
# steep standing crest; at the 2.2 wave the tank's volume drifts by 5e-3 m^2 and its energy by +4 %
# once the standing wave forms, and cutoffs of 4, 5, 6 harmonics give the wall range 1.10-1.14 x 2 H_I:
# an estimate with a few per cent of uncertainty, not a judged reference.
import argparse
from math import factorial
import numpy as np
from scipy.fft import dct, idct, idst

p = argparse.ArgumentParser()
p.add_argument('--period', type=float, default=0.8)
p.add_argument('--amplitude', type=float, default=0.0382, help='first-harmonic amplitude a of the train (m)')
p.add_argument('--depth', type=float, default=0.4)
p.add_argument('--order', type=int, default=5)
p.add_argument('--cutoff', type=float, default=5.0, help='modes kept up to this multiple of k')
p.add_argument('--points-per-metre', type=float, default=64.0)
p.add_argument('--tank', type=float, default=24.0)
p.add_argument('--gap', type=float, default=5.0, help='front (half height) to the wall at t = 0 (m)')
p.add_argument('--train', type=float, default=12.0)
p.add_argument('--incident-distance', type=float, default=3.5)
p.add_argument('--duration', type=float, default=24.0)
p.add_argument('--distances', default='0,0.49,0.98,1.48')
args = p.parse_args()

g, d, T = 9.81, args.depth, args.period
w0 = 2 * np.pi / T
k0 = w0 * w0 / g
for _ in range(200):
    k0 = w0 * w0 / (g * np.tanh(k0 * d))
Lt = args.tank
N = int(round(Lt * args.points_per_metre))
x = np.linspace(0, Lt, N + 1)
n = np.arange(N + 1)
kn = np.pi * n / Lt
th = np.tanh(np.minimum(kn * d, 50.0))
coef = lambda f: dct(f, type=1) / N
val = lambda c: idct(c * N, type=1)


def deriv(f):
    out = np.zeros_like(f)
    out[1:-1] = idst((-kn * coef(f))[1:-1] * N, type=1)
    return out


keep = (kn <= args.cutoff * k0).astype(float)
filt = np.exp(-36 * (kn / (args.cutoff * k0)) ** 36)
M = args.order
dz = lambda c, l: c * kn ** l * (th if l % 2 else 1.0)


def rhs(eta, phis):
    cs = []
    for m in range(1, M + 1):
        f = phis.copy() if m == 1 else -sum(eta ** l / factorial(l) * val(dz(cs[m - l - 1], l)) for l in range(1, m))
        cs.append(coef(f) * keep)
    W = sum(eta ** l / factorial(l) * val(dz(cs[m - 1], l + 1)) for m in range(1, M + 1) for l in range(0, M - m + 1))
    ex, px = deriv(eta), deriv(phis)
    return -ex * px + (1 + ex * ex) * W, -g * eta - 0.5 * px * px + 0.5 * (1 + ex * ex) * W * W


a = args.amplitude
xe = Lt - args.gap
xs = xe - args.train
ramp = 2 * np.pi / k0
E = 0.25 * (1 + np.tanh((x - xs) / ramp)) * (1 - np.tanh((x - xe) / ramp))
kd = k0 * d
s, c = np.sinh(kd), np.cosh(kd)
eta = E * (a * np.cos(k0 * x) + E * k0 * a * a / 4 * c * (2 + np.cosh(2 * kd)) / s ** 3 * np.cos(2 * k0 * x))
phis = E * a * g / w0 * np.sin(k0 * x) + E * E * (3 / 8 * a * a * w0 * np.cosh(2 * kd) / s ** 4 + a * a * w0 / 2) * np.sin(2 * k0 * x)
dist = [args.incident_distance] + [float(v) for v in args.distances.split(',')]
gi = [int(round((Lt - q) / Lt * N)) for q in dist]
dt = T / 64
ts, rec, energy, volume = [], [], [], []
t = 0.0
for step in range(int(round(args.duration / dt)) + 1):
    r1 = rhs(eta, phis)
    if step % 2 == 0:
        ts.append(t)
        rec.append(eta[gi].copy())
        wq = np.full(N + 1, Lt / N)
        wq[[0, -1]] *= 0.5
        energy.append(0.5 * np.sum(wq * phis * r1[0]) + 0.5 * g * np.sum(wq * eta * eta))
        volume.append(np.sum(wq * eta))
    r2 = rhs(eta + dt / 2 * r1[0], phis + dt / 2 * r1[1])
    r3 = rhs(eta + dt / 2 * r2[0], phis + dt / 2 * r2[1])
    r4 = rhs(eta + dt * r3[0], phis + dt * r3[1])
    eta = val(coef(eta + dt / 6 * (r1[0] + 2 * r2[0] + 2 * r3[0] + r4[0])) * filt)
    phis = val(coef(phis + dt / 6 * (r1[1] + 2 * r2[1] + 2 * r3[1] + r4[1])) * filt)
    t += dt
    if not np.all(np.isfinite(eta)):
        raise SystemExit('the surface stopped being finite at t = %.2f s' % t)
ts, rec = np.array(ts), np.array(rec)


def first_harmonic(e, t0, t1):
    m = (ts >= t0 - 1e-9) & (ts < t1 - 1e-9)
    return 2 * abs(np.mean(e[m] * np.exp(-1j * w0 * ts[m])))


def phase_range(e, t0, t1):
    m = (ts >= t0 - 1e-9) & (ts < t1 - 1e-9)
    bins = np.floor(((ts[m] - t0) / T % 1.0) * 32 + 1e-6).astype(int) % 32
    avg = np.array([e[m][bins == b].mean() for b in range(32)])
    return avg.max() - avg.min()


cg = w0 / k0 * 0.5 * (1 + 2 * kd / np.sinh(2 * kd))
L = 2 * np.pi / k0
# Incident only: after the front's full height (two ramps behind its half height) reached the gauge,
# before the reflection of the front's foot (two ramps ahead) came back to it.
ti0 = (args.gap - args.incident_distance + 2 * L) / cg
ti1 = ti0 + np.floor(((args.gap + args.incident_distance - 2 * L) / cg - ti0) / T) * T
a_inc, h_inc = first_harmonic(rec[:, 0], ti0, ti1), phase_range(rec[:, 0], ti0, ti1)
print('k = %.4f /m, L = %.3f m, c_g = %.3f m/s, N = %d' % (k0, L, cg, N))
print('incident at %.2f m, %.2f-%.2f s: a_I = %.5f m (%.4f a), H_I = %.5f m' % (args.incident_distance, ti0, ti1, a_inc, a_inc / a, h_inc))
formed = (args.gap + 2 * L + max(dist[1:])) / cg
for t0 in np.arange(formed, args.duration - 4 * T + 1e-9, 2 * T):
    print('window %5.2f-%5.2f s: ' % (t0, t0 + 4 * T) + '  '.join(
        'x=%.2f m %.3f' % (q, phase_range(rec[:, j + 1], t0, t0 + 4 * T) / (2 * h_inc)) for j, q in enumerate(dist[1:])) +
        '   (range / 2 H_I)')
print('energy drift %+.2f %%, volume drift %.2e m^2' % (100 * (energy[-1] / energy[0] - 1), volume[-1] - volume[0]))
