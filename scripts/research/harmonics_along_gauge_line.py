#!/usr/bin/env python3
# Harmonics of a standing wave along a run's gauge line E (research script, not built or tested):
# for the first three harmonics of the wave period, least squares of each gauge's complex amplitude
# over the window for free waves travelling to and from the wall and the parts bound to the first
# harmonic (stop 46: the 2.2 antinodes' growth with resolution sits in the harmonics above the first).
# Usage: harmonics_along_gauge_line.py RUN_DIR... [--period 0.8] [--depth 0.4] [--window 10.0 13.2]
import argparse

import numpy as np

parser = argparse.ArgumentParser()
parser.add_argument("runs", nargs="+", help="run directories holding probes/wave_gauges.csv")
parser.add_argument("--period", type=float, default=0.8, help="wave period T (s)")
parser.add_argument("--depth", type=float, default=0.4, help="water depth d (m)")
parser.add_argument("--window", type=float, nargs=2, default=[10.0, 13.2], help="start and end (s)")
parser.add_argument("--k-factor", type=float, default=1.02, help="first harmonic's k over linear theory's")
arguments = parser.parse_args()
gravity = 9.81
omega = 2 * np.pi / arguments.period


def wavenumber(frequency):
    """Linear dispersion: frequency^2 = g k tanh(k d), by fixed-point iteration."""
    k = frequency * frequency / gravity
    for _ in range(200):
        k = frequency * frequency / (gravity * np.tanh(k * arguments.depth))
    return k


k1 = wavenumber(omega) * arguments.k_factor
for run in arguments.runs:
    path = run.rstrip("/") + "/probes/wave_gauges.csv"
    header = open(path).readline().strip().split(",")
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    columns = {name: table[:, i] for i, name in enumerate(header)}
    line = [name for name in header if name.startswith("E_x")]
    x = np.array([float(name[3:-len("_eta_m")]) for name in line])
    t = columns["time_s"]
    inside = (t >= arguments.window[0]) & (t < arguments.window[1] - 1e-9)
    print(f"{run}: {len(line)} gauges over x = {x.min():.3f}-{x.max():.3f} m, {arguments.window[0]}-{arguments.window[1]} s")
    for n in (1, 2, 3):
        amplitude = np.array([2 * np.mean(columns[name][inside] * np.exp(-1j * n * omega * t[inside])) for name in line])
        free = wavenumber(n * omega) if n > 1 else k1
        parts = {"free toward the wall": np.exp(-1j * free * x), "free back": np.exp(1j * free * x)}
        if n == 1:
            parts.update({"bound 3k toward": np.exp(-3j * k1 * x), "bound 3k back": np.exp(3j * k1 * x)})
        else:
            parts.update({f"bound {n}k toward": np.exp(-n * 1j * k1 * x), f"bound {n}k back": np.exp(n * 1j * k1 * x)})
            if n == 2:
                parts["uniform"] = np.ones_like(x)
            if n == 3:
                parts.update({"k toward": np.exp(-1j * k1 * x), "k back": np.exp(1j * k1 * x)})
        basis = np.array(list(parts.values())).T
        solution = np.linalg.lstsq(basis, amplitude, rcond=None)[0]
        unexplained = np.linalg.norm(amplitude - basis @ solution) / np.linalg.norm(amplitude)
        terms = ", ".join(f"{name} {abs(value) * 1000:.2f} mm" for name, value in zip(parts, solution))
        print(f"  harmonic {n}: largest {abs(amplitude).max() * 1000:.2f} mm; {terms}; unexplained {unexplained:.3f}")
