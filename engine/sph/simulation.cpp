// The SPH time step, in the order of the paper's algorithm: neighbour search, wall boundary
// (Adami et al. 2012), CSPM correction (Chen & Beraun 1999), Riemann or delta-SPH interaction,
// symplectic integration, Colagrossi-Landrini density filter, guards.
#include "engine/sph/simulation.hpp"

#include "engine/sph/deterministic_sum.hpp"
#include "engine/sph/fluid_passes.hpp"
#include "engine/sph/kernel_correction.hpp"
#include "engine/sph/kernels.hpp"
#include "engine/sph/shifting_passes.hpp"
#include "engine/sph/sph_schemes.hpp"
#include "engine/sph/wall_boundary.hpp"

#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>
#include <variant>

namespace flumelab {

namespace {

enum Phase : std::size_t {
  neighbour_phase,
  boundary_phase,
  correction_phase,
  momentum_phase,
  continuity_phase,
  integration_phase,
  filter_phase,
  shifting_phase,
  guard_phase
};

std::vector<std::string> phase_names() {
  return {"neighbour_search", "boundary",    "kernel_correction", "momentum",
          "continuity",       "integration", "density_filter",    "shifting", "guards"};
}

using KernelVariant = std::variant<WendlandC2Kernel, WendlandC4Kernel, CubicSplineKernel>;
using SchemeVariant =
    std::variant<RiemannScheme<LowDissipationRiemannSolver>, RiemannScheme<DissipativeRiemannSolver>, DeltaSphScheme>;

KernelVariant make_kernel(const SolverSettings& c, Real h) {
  if (c.sph.kernel == KernelType::cubic_spline) return CubicSplineKernel(h);
  if (c.sph.kernel == KernelType::wendland_c4) return WendlandC4Kernel(h);
  return WendlandC2Kernel(h);
}

SchemeVariant make_scheme(const SolverSettings& c, Real h) {
  const Real c0 = c.sound_speed();
  ViscosityParameters viscosity{c.sph.artificial_viscosity_alpha, c.sph.artificial_viscosity_beta, h, c0};
  const Real rho0 = c.physics.rest_density_kg_m3;
  const Real impedance = rho0 * c0;
  HydrostaticReference hydrostatic;
  if (c.sph.hydrostatic_correction) hydrostatic = HydrostaticReference{Vec(0.0, -c.physics.gravity_m_s2), rho0, c0};
  if (c.sph.scheme == Scheme::delta_sph) return DeltaSphScheme{c.sph.delta_sph_coefficient, h, c0, viscosity, hydrostatic};
  if (c.sph.riemann_limiter == RiemannLimiter::none)
    return RiemannScheme<DissipativeRiemannSolver>{
        DissipativeRiemannSolver{impedance, c0, {}, c.sph.riemann_velocity_dissipation}, viscosity, hydrostatic};
  return RiemannScheme<LowDissipationRiemannSolver>{
      LowDissipationRiemannSolver{impedance, c0, LowDissipationLimiter{c.sph.riemann_limiter_eta},
                                  c.sph.riemann_velocity_dissipation},
      viscosity, hydrostatic};
}

// Calls pass(A{}, B{}) with std::true_type / std::false_type for the two run-time flags, so the
// pair loops get them as template arguments.
template <class Pass>
void with_flags(bool a, bool b, Pass&& pass) {
  using yes = std::true_type;
  using no = std::false_type;
  if (a)
    b ? pass(yes{}, yes{}) : pass(yes{}, no{});
  else
    b ? pass(no{}, yes{}) : pass(no{}, no{});
}

const char* kind_name(ParticleKind k) {
  switch (k) {
    case ParticleKind::fluid: return "fluid";
    case ParticleKind::wall: return "wall";
    case ParticleKind::moving_wall: return "moving wall";
  }
  return "?";
}

}  // namespace

struct Simulation::Implementation {
  Implementation(KernelVariant k, SchemeVariant s) : kernel(std::move(k)), scheme(std::move(s)) {}
  KernelVariant kernel;
  SchemeVariant scheme;
  bool kernel_correction = true;
  bool corrected_continuity = false;  // CSPM in the continuity equation too (kernel_correction = "cspm")
  bool corrected_momentum = true;     // CSPM in the momentum equation (not with "cspm-gradient" or "none")
  // The passes carry pressure gradients and the Riemann dissipation is reconstructed along them
  // (riemann_reconstruction = "linear").
  bool pressure_gradient = false;
  bool no_slip = false;
  GradientCorrectionLimits correction_limits;
  std::vector<Vec> body_acceleration;  // per body, at the evaluation time
  ShiftingParameters shifting;
  ShiftingScratch shifting_scratch;
};

Simulation::Simulation(SolverSettings settings, ParticleFields particles, Vec domain_min, Vec domain_max)
    : settings_(std::move(settings)),
      particles_(std::move(particles)),
      search_(domain_min, domain_max, 2.0 * settings_.smoothing_length(), 0.05),
      eos_{settings_.physics.rest_density_kg_m3, settings_.sound_speed()},
      h_(settings_.smoothing_length()),
      gravity_(0.0, -settings_.physics.gravity_m_s2),
      implementation_(std::make_unique<Implementation>(make_kernel(settings_, settings_.smoothing_length()),
                                                       make_scheme(settings_, settings_.smoothing_length()))),
      timers_(phase_names()) {
  implementation_->kernel_correction = settings_.sph.kernel_correction != KernelCorrection::none;
  implementation_->corrected_continuity = settings_.sph.kernel_correction == KernelCorrection::both;
  implementation_->corrected_momentum = settings_.sph.kernel_correction == KernelCorrection::momentum ||
                                        settings_.sph.kernel_correction == KernelCorrection::both;
  implementation_->pressure_gradient = settings_.sph.scheme == Scheme::riemann &&
                                       settings_.sph.riemann_reconstruction == RiemannReconstruction::linear;
  implementation_->no_slip = settings_.sph.wall_condition == WallCondition::no_slip;
  implementation_->shifting.coefficient = settings_.sph.shifting_coefficient;
  implementation_->shifting.kernel_at_spacing = kernel_value(settings_.sph.dp_m);
  implementation_->shifting.wall_gap = settings_.sph.shifting_wall_gap * settings_.sph.dp_m;
  fluid_count_ = particles_.count(ParticleKind::fluid);
  int bodies = 1;
  for (auto b : particles_.body) bodies = std::max(bodies, b + 1);
  motions_.resize(bodies);
  implementation_->body_acceleration.assign(bodies, Vec::Zero());
  search_.update(particles_, true);
  refresh_derived_state();
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::set_body_motion(int body, std::unique_ptr<BodyMotion> motion) {
  if (body <= 0) throw std::invalid_argument("set_body_motion: body 0 is the fixed boundary");
  if (body >= static_cast<int>(motions_.size())) {
    motions_.resize(body + 1);
    implementation_->body_acceleration.resize(body + 1, Vec::Zero());
  }
  motions_[body] = std::move(motion);
  move_bodies(time_);
}

void Simulation::add_solid_face(SolidFace face) {
  if (face.body < 0 || !(face.depth > 0.0) || !(face.along_end > face.along_begin) || !(face.normal.norm() > 0.0))
    throw std::invalid_argument("add_solid_face: face " + face.name + " needs a body >= 0, a normal, depth > 0 and "
                                "along_end > along_begin");
  face.normal.normalize();
  faces_.push_back(std::move(face));
  face_returns_.push_back(0);
}

// Fluid that got behind a face (through the seam under a paddle at fine dp, where nothing
// dissipates the squeeze at its corner) is put back in front of it; each return is counted.
void Simulation::return_particles_across_faces(Real time) {
  ParticleFields& p = particles_;
  const long long n = static_cast<long long>(p.size());
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const SolidFace& face = faces_[f];
    const BodyMotion* motion = body_motion(face.body);
    const Vec point = face.point + (motion ? motion->displacement(time) : Vec::Zero());
    const Vec face_velocity = motion ? motion->velocity(time) : Vec::Zero();
    long long returned = 0;
#pragma omp parallel for reduction(+ : returned) schedule(static)
    for (long long k = 0; k < n; ++k) {
      if (!is_fluid(p.kind[k])) continue;
      if (return_across_face(p.position[k], p.velocity[k], point, face.normal, face.along_begin, face.along_end,
                             face.depth, face_velocity))
        ++returned;
    }
    face_returns_[f] += returned;
  }
}

BodyMotion* Simulation::body_motion(int body) {
  return const_cast<BodyMotion*>(std::as_const(*this).body_motion(body));
}

const BodyMotion* Simulation::body_motion(int body) const {
  return body > 0 && body < static_cast<int>(motions_.size()) ? motions_[body].get() : nullptr;
}

Real Simulation::kernel_value(Real r) const {
  return std::visit([r](const auto& kernel) { return kernel.value(r); }, implementation_->kernel);
}

void Simulation::move_bodies(Real time) {
  auto& impl = *implementation_;
  for (std::size_t b = 0; b < motions_.size(); ++b)
    impl.body_acceleration[b] = motions_[b] ? motions_[b]->acceleration(time) : Vec::Zero();
  const std::size_t n = particles_.size();
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < static_cast<long long>(n); ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const int b = particles_.body[i];
    if (particles_.kind[i] == ParticleKind::fluid || b <= 0 || !motions_[b]) continue;
    particles_.position[i] = particles_.reference_position[i] + motions_[b]->displacement(time);
    particles_.velocity[i] = motions_[b]->velocity(time);
  }
}

namespace {

// Wall boundary phase: pressure, density and presented velocity of every boundary particle;
// pressure and volume of every particle.
template <class Kernel>
void compute_boundary_states(const Kernel& kernel, const NeighbourSearch& search, ParticleFields& p,
                             const TaitEquationOfState& eos, const Vec& gravity,
                             const std::vector<Vec>& body_acceleration, bool no_slip,
                             std::vector<Vec>& presented_velocity, std::vector<Real>& volume,
                             std::vector<Real>& inverse_density, std::vector<Real>& pressure_ratio,
                             std::vector<Real>& boundary_flag) {
  const std::size_t n = p.size();
  boundary_flag.resize(n);
  presented_velocity.resize(n);
  volume.resize(n);
  inverse_density.resize(n);
  pressure_ratio.resize(n);
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < static_cast<long long>(n); ++k) {
    if (!is_fluid(p.kind[k])) continue;
    p.pressure[k] = eos.pressure(p.density[k]);
    presented_velocity[k] = p.velocity[k];
    boundary_flag[k] = 0.0;
    inverse_density[k] = 1.0 / p.density[k];
    volume[k] = p.mass[k] * inverse_density[k];
    pressure_ratio[k] = p.pressure[k] * inverse_density[k] * inverse_density[k];
  }
  // Walls never pull on the fluid: above the free surface the extrapolation gives tension that
  // would glue water to the walls, so wall pressure is clipped at zero (gauge pressure).
  const Real lowest_pressure = 0.0;
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < static_cast<long long>(n); ++k) {
    const Index w = static_cast<Index>(k);
    if (is_fluid(p.kind[w])) continue;
    WallSums sums;
    // A plate particle extrapolates from the fluid on its own side only (the half-space its normal
    // points into); the plate's other side has its own copy of the particle.
    const std::uint8_t seen_by = p.visibility[w];
    const Vec normal = p.normal[w];
    search.for_each_neighbour(p.position, w, [&](Index f, const Vec& r_wf, Real distance) {
      // The fluid that sees this particle (r_fw . n, the fluid's side of it) is the fluid it sees.
      if (!is_fluid(p.kind[f]) || !sees_from_side(seen_by, -r_wf.dot(normal))) return;
      add_wall_neighbour(sums, kernel.value(distance), p.pressure[f], p.density[f], p.velocity[f], r_wf);
    });
    const Real pressure = std::max(lowest_pressure, wall_pressure(sums, gravity, body_acceleration[p.body[w]]));
    p.pressure[w] = pressure;
    p.density[w] = sums.weight > 0.0 ? eos.density(pressure) : eos.rest_density;
    presented_velocity[w] = wall_presented_velocity(sums, p.velocity[w], no_slip);
    boundary_flag[w] = 1.0;
    inverse_density[w] = 1.0 / p.density[w];
    volume[w] = p.mass[w] * inverse_density[w];
    pressure_ratio[w] = pressure * inverse_density[w] * inverse_density[w];
  }
}

}  // namespace

void Simulation::prepare_pass(bool update_correction) {
  auto& impl = *implementation_;
  timers_.time(neighbour_phase, [&] {
    try {
      search_.update(particles_);
    } catch (const std::out_of_range& e) {
      std::ostringstream m;
      m << "t = " << time_ << " s, step " << steps_ << ": " << e.what();
      throw SimulationFailure(m.str());
    }
  });
  std::visit(
      [&](const auto& kernel) {
        timers_.time(boundary_phase, [&] {
          compute_boundary_states(kernel, search_, particles_, eos_, gravity_, impl.body_acceleration, impl.no_slip,
                                  extrapolated_velocity_, volume_, inverse_density_, pressure_ratio_,
                                  boundary_flag_);
        });
        if (impl.kernel_correction && update_correction)
          timers_.time(correction_phase,
                       [&] {
                         compute_gradient_corrections(kernel, search_, particles_, volume_, impl.correction_limits);
                       });
      },
      impl.kernel);
}

PassFields Simulation::pass_fields(const std::vector<Real>& pressure_ratio) const {
  const ParticleFields& p = particles_;
  return {extrapolated_velocity_.data()->data(), p.velocity.data()->data(), p.density.data(),
          p.pressure.data(),  p.mass.data(),           volume_.data(),
          inverse_density_.data(), pressure_ratio.data(), boundary_flag_.data(),
          p.gradient_correction.data()->data(), p.pressure_gradient.data()->data()};
}

void Simulation::run_pass(bool momentum) {
  auto& impl = *implementation_;
  ParticleFields& p = particles_;
  const PassFields fields = pass_fields(pressure_ratio_);
  std::visit(
      [&](const auto& kernel) {
        std::visit(
            [&](const auto& scheme) {
              // The passes carry pressure gradients only for the reconstructed dissipation (9 % of
              // the bench flume's time).
              if (momentum)
                timers_.time(momentum_phase, [&] {
                  with_flags(impl.corrected_momentum, impl.pressure_gradient, [&](auto corrected, auto with_gradient) {
                    compute_momentum<decltype(with_gradient)::value, decltype(corrected)::value>(
                        kernel, scheme, search_, p, fields, gravity_);
                  });
                });
              else
                timers_.time(continuity_phase, [&] {
                  with_flags(impl.corrected_continuity, impl.pressure_gradient,
                             [&](auto corrected, auto with_gradient) {
                               compute_continuity<decltype(corrected)::value, decltype(with_gradient)::value>(
                                   kernel, scheme, search_, p, fields, impl.kernel_correction,
                                   impl.correction_limits, next_correction_);
                             });
                  if (impl.kernel_correction)
                    for (std::size_t k = 0; k < p.size(); ++k)
                      if (is_fluid(p.kind[k])) p.gradient_correction[k] = next_correction_[k];
                });
            },
            impl.scheme);
      },
      impl.kernel);
}

void Simulation::refresh_derived_state() {
  move_bodies(time_);
  prepare_pass(true);
  run_pass(true);
  run_pass(false);
}

std::size_t Simulation::memory_bytes() const {
  std::size_t bytes = 0;
  particles_.for_each_field([&](const FieldDescriptor&, const auto& array) {
    bytes += array.capacity() * sizeof(array[0]);
  });
  auto add = [&](const auto& array) { bytes += array.capacity() * sizeof(array[0]); };
  add(extrapolated_velocity_);
  add(volume_);
  add(inverse_density_);
  add(pressure_ratio_);
  add(boundary_flag_);
  add(next_correction_);
  return bytes + search_.memory_bytes() + implementation_->shifting_scratch.bytes();
}

Real Simulation::max_fluid_speed() const {
  Real vmax = 0.0;
  const std::size_t n = particles_.size();
#pragma omp parallel for reduction(max : vmax) schedule(static)
  for (long long k = 0; k < static_cast<long long>(n); ++k)
    if (is_fluid(particles_.kind[k])) vmax = std::max(vmax, particles_.velocity[k].norm());
  return vmax;
}

Real Simulation::choose_time_step(Real time_limit) {
  Real amax = 0.0;
  const std::size_t n = particles_.size();
#pragma omp parallel for reduction(max : amax) schedule(static)
  for (long long k = 0; k < static_cast<long long>(n); ++k)
    if (is_fluid(particles_.kind[k])) amax = std::max(amax, particles_.acceleration[k].norm());
  max_acceleration_ = amax;
  const Real vmax = max_fluid_speed();
  last_speed_ = vmax;
  const Real c0 = eos_.sound_speed;
  Real dt = settings_.sph.cfl * h_ / (c0 + vmax);
  last_limit_ = TimeStepLimit::acoustic;
  if (amax > 0.0) {
    const Real dt_force = 0.25 * std::sqrt(h_ / amax);
    if (dt_force < dt) {
      dt = dt_force;
      last_limit_ = TimeStepLimit::force;
    }
  }
  const Real alpha = settings_.sph.artificial_viscosity_alpha;
  if (alpha > 0.0) {
    const Real nu = alpha * h_ * c0 / 8.0;
    const Real dt_viscous = 0.125 * h_ * h_ / nu;
    if (dt_viscous < dt) {
      dt = dt_viscous;
      last_limit_ = TimeStepLimit::viscous;
    }
  }
  const Real remaining = time_limit - time_;
  if (remaining > 0.0 && remaining < dt) {
    dt = remaining;
    last_limit_ = TimeStepLimit::output;
  }
  return dt;
}

// Position-Verlet step of Zhang, Hu & Adams (2017): density and position half steps, the
// momentum pass at the mid point, the velocity step, the second position half step, then the
// continuity pass at the end point and the second density half step.
Real Simulation::step(Real time_limit) {
  ParticleFields& p = particles_;
  const long long n = static_cast<long long>(p.size());
  const Real dt = choose_time_step(time_limit);
  const Real half = 0.5 * dt;

  timers_.time(integration_phase, [&] {
#pragma omp parallel for schedule(static)
    for (long long k = 0; k < n; ++k) {
      if (!is_fluid(p.kind[k])) continue;
      p.density[k] += half * p.density_rate[k];
      p.position[k] += half * p.velocity[k];
    }
  });
  move_bodies(time_ + half);
  prepare_pass(false);  // CSPM matrices from the previous continuity pass (half a step old)
  run_pass(true);

  timers_.time(integration_phase, [&] {
    const DampingZone& damping = settings_.damping;
    const bool damped = damping.active();
    const Real zone = damping.end_x_m - damping.start_x_m;
#pragma omp parallel for schedule(static)
    for (long long k = 0; k < n; ++k) {
      if (!is_fluid(p.kind[k])) continue;
      p.velocity[k] += dt * p.acceleration[k];
      if (damped && p.position[k].x() > damping.start_x_m) {
        // Passive damping zone: velocity relaxed at a rate ramped quadratically over the zone.
        const Real xi = std::min(1.0, (p.position[k].x() - damping.start_x_m) / zone);
        p.velocity[k] *= std::exp(-damping.strength_per_s * xi * xi * dt);
      }
      p.position[k] += half * p.velocity[k];
    }
    viscous_dissipation_ -= dt * deterministic_sum(p.size(), [&](std::size_t k) { return p.viscous_power[k]; });
    wall_work_ += dt * deterministic_sum(p.size(), [&](std::size_t k) { return p.wall_power[k]; });
  });
  if (!faces_.empty()) timers_.time(integration_phase, [&] { return_particles_across_faces(time_ + dt); });
  move_bodies(time_ + dt);
  prepare_pass(false);
  run_pass(false);      // also gathers the CSPM matrices for the next step

  timers_.time(integration_phase, [&] {
#pragma omp parallel for schedule(static)
    for (long long k = 0; k < n; ++k)
      if (is_fluid(p.kind[k])) p.density[k] += half * p.density_rate[k];
    internal_eq10_ += dt * deterministic_sum(p.size(), [&](std::size_t k) { return p.internal_energy_rate[k]; });
  });
  time_ += dt;
  ++steps_;
  last_dt_ = dt;
  const int interval = settings_.sph.density_filter_interval;
  if (interval > 0 && steps_ % interval == 0)
    timers_.time(filter_phase, [&] {
      const Real before = fluid_energy();
      apply_density_filter();
      filter_change_ += fluid_energy() - before;
    });
  const int shift_every = settings_.sph.shifting_interval;
  if (settings_.sph.shifting != ParticleShifting::none && shift_every > 0 && steps_ % shift_every == 0)
    timers_.time(shifting_phase, [&] {
      const Real before = fluid_energy();
      shift_particles(dt * shift_every);
      if (!faces_.empty()) return_particles_across_faces(time_);
      shifting_change_ += fluid_energy() - before;
    });
  timers_.time(guard_phase, [&] { check_guards(); });
  for (auto& motion : motions_)
    if (motion) motion->advance(time_, *this);
  return dt;
}

void Simulation::apply_density_filter() {
  timers_.time(neighbour_phase, [&] { search_.update(particles_); });
  ParticleFields& p = particles_;
  const std::size_t n = p.size();
  // The filtered densities go into pressure_ratio_ as scratch: the next step's boundary phase
  // recomputes it from the densities before anything reads it.
  std::vector<Real>& filtered = pressure_ratio_;
  filtered.resize(n);
  const Real hydrostatic_gravity = settings_.sph.hydrostatic_correction ? settings_.physics.gravity_m_s2 : 0.0;
  std::visit(
      [&](const auto& kernel) {
#pragma omp parallel for schedule(static)
        for (long long k = 0; k < static_cast<long long>(n); ++k) {
          const Index i = static_cast<Index>(k);
          if (!is_fluid(p.kind[i])) {
            filtered[i] = p.density[i];
            continue;
          }
          // Each neighbour's density carried to particle i's height along the hydrostatic state,
          // rho_j + rho_j g (z_j - z_i) / c(rho_j)^2, before the Shepard average: a still column
          // is then left exactly as it is, also at the free surface, where the plain average of the
          // denser water below raised the top layer's pressure and lifted it (the water's area
          // under its surface grew 1.2 % in 10 s of still water at d/dp = 20).
          const Real z_i = p.position[i].y();
          Real mass_sum = 0.0;
          Real volume_sum = 0.0;
          search_.for_each_neighbour(p.position, i, [&](Index j, const Vec&, Real distance) {
            if (!p.visible_from(j, p.position[i])) return;
            const Real w = kernel.value(distance);
            const Real volume = p.mass[j] / p.density[j] * w;
            const Real c = eos_.local_sound_speed(p.density[j]);
            mass_sum += volume * (p.density[j] * (1.0 + hydrostatic_gravity * (p.position[j].y() - z_i) / (c * c)));
            volume_sum += volume;
          });
          filtered[i] = volume_sum > 0.0 ? mass_sum / volume_sum : p.density[i];
        }
      },
      implementation_->kernel);
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(p.kind[i])) p.density[i] = filtered[i];
}

void Simulation::shift_particles(Real dt) {
  auto& impl = *implementation_;
  // The lists and the wall states are those of the step's end point (its continuity pass).
  std::visit(
      [&](const auto& kernel) {
        compute_shifting(kernel, search_, particles_, volume_.data(), boundary_flag_.data(), impl.shifting,
                         impl.correction_limits, h_, last_speed_, dt, settings_.sph.dp_m, impl.shifting_scratch);
        const ShiftingSummary s = apply_shifting(kernel, search_, particles_, impl.shifting, impl.shifting_scratch);
        last_shift_ = {s.interior, s.near_surface, s.surface, s.largest};
      },
      impl.kernel);
}

void Simulation::check_guards() const {
  const ParticleFields& p = particles_;
  const Real rho0 = eos_.rest_density;
  const Real low = 0.8 * rho0, high = 1.2 * rho0;
  const long long n = static_cast<long long>(p.size());
  // The first offending particle in storage order (deterministic for any thread count).
  long long first = n;
#pragma omp parallel for reduction(min : first) schedule(static)
  for (long long k = 0; k < n; ++k) {
    if (!is_fluid(p.kind[k])) continue;
    const bool ok = std::isfinite(p.position[k].x()) && std::isfinite(p.position[k].y()) &&
                    std::isfinite(p.velocity[k].x()) && std::isfinite(p.velocity[k].y()) &&
                    p.density[k] >= low && p.density[k] <= high && search_.contains(p.position[k]);
    if (!ok) first = std::min(first, k);
  }
  if (first == n) return;
  const std::size_t i = static_cast<std::size_t>(first);
  std::ostringstream m;
  m << "t = " << time_ << " s, step " << steps_ << ": " << kind_name(p.kind[i]) << " particle " << p.id[i] << " at ("
    << p.position[i].x() << ", " << p.position[i].y() << ") ";
  if (!std::isfinite(p.position[i].x()) || !std::isfinite(p.position[i].y()))
    m << "field position is not finite";
  else if (!std::isfinite(p.velocity[i].x()) || !std::isfinite(p.velocity[i].y()))
    m << "field velocity is not finite";
  else if (!std::isfinite(p.density[i]))
    m << "field density is not finite";
  else if (p.density[i] < low || p.density[i] > high)
    m << "field density = " << p.density[i] << " kg/m^3 is outside [" << low << ", " << high
      << "] kg/m^3 (0.8 to 1.2 rho0)";
  else
    m << "field position left the domain";
  throw SimulationFailure(m.str());
}

Real Simulation::fluid_energy() const {
  const ParticleFields& p = particles_;
  return deterministic_sum(p.size(), [&](std::size_t k) {
    if (!is_fluid(p.kind[k])) return 0.0;
    return particle_kinetic_energy(p.mass[k], p.velocity[k]) +
           particle_potential_energy(p.mass[k], gravity_, p.position[k]) +
           particle_internal_energy(p.mass[k], eos_, p.density[k]);
  });
}

EnergyBudget Simulation::energy() const {
  const ParticleFields& p = particles_;
  const std::size_t n = p.size();
  EnergyBudget e;
  e.kinetic = deterministic_sum(n, [&](std::size_t k) {
    return is_fluid(p.kind[k]) ? particle_kinetic_energy(p.mass[k], p.velocity[k]) : 0.0;
  });
  e.potential = deterministic_sum(n, [&](std::size_t k) {
    return is_fluid(p.kind[k]) ? particle_potential_energy(p.mass[k], gravity_, p.position[k]) : 0.0;
  });
  e.internal = deterministic_sum(n, [&](std::size_t k) {
    return is_fluid(p.kind[k]) ? particle_internal_energy(p.mass[k], eos_, p.density[k]) : 0.0;
  });
  e.internal_eq10 = internal_eq10_;
  e.viscous_dissipation = viscous_dissipation_;
  e.wall_work = wall_work_;
  e.filter_change = filter_change_;
  e.shifting_change = shifting_change_;
  return e;
}

std::vector<EnergyExchange> Simulation::energy_exchange_by_particle() const {
  const ParticleFields& p = particles_;
  const auto& impl = *implementation_;
  // p / rho^2 of the evaluation afresh: the density filter keeps its scratch in pressure_ratio_.
  std::vector<Real> pressure_ratio(p.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    pressure_ratio[k] = p.pressure[k] * inverse_density_[k] * inverse_density_[k];
  const PassFields fields = pass_fields(pressure_ratio);
  std::vector<EnergyExchange> parts(p.size());
  std::visit(
      [&](const auto& kernel) {
        std::visit(
            [&](const auto& scheme) {
#pragma omp parallel for schedule(static)
              for (long long k = 0; k < static_cast<long long>(p.size()); ++k) {
                const Index i = static_cast<Index>(k);
                if (!is_fluid(p.kind[i])) continue;
                const PairParticle particle_i = pair_particle(fields, i);
                const CorrectionMatrix l_i = correction_matrix(fields.correction, i);
                // The evaluation's velocity, as the compression terms read it (shifting has since
                // carried p.velocity along its move).
                const Vec v_i(particle_i.vx, particle_i.vz);
                const Real m_i = p.mass[i];
                EnergyExchange& e = parts[i];
                search_.for_each_neighbour(p.position, i, [&](Index j, const Vec& r, Real distance) {
                  if (j == i || distance <= 0.0 || !p.visible_from(j, p.position[i])) return;
                  const PairParticle particle_j = pair_particle(fields, j);
                  PairGeometry corrected = pair_geometry(kernel, r.x(), r.y(), distance, l_i,
                                                         correction_matrix(fields.correction, j));
                  PairGeometry plain = corrected;
                  plain.gx = plain.raw_gx;
                  plain.gz = plain.raw_gz;
                  if (!impl.corrected_momentum) corrected = plain;  // the force the momentum pass applies
                  const MomentumTerm force = scheme.momentum(corrected, particle_i, particle_j);
                  e.pressure_power += m_i * (v_i.x() * force.pressure_x + v_i.y() * force.pressure_z);
                  const MomentumTerm plain_force = scheme.momentum(plain, particle_i, particle_j);
                  const Real plain_power = m_i * (v_i.x() * plain_force.pressure_x + v_i.y() * plain_force.pressure_z);
                  // (p_i / rho_i^2) rho_i V_j with the evaluation's densities (p.density has moved on since).
                  const Real compression = m_i * particle_i.pressure * particle_i.inverse_density * particle_j.volume *
                                           ((particle_i.vx - particle_j.vx) * plain.gx +
                                            (particle_i.vz - particle_j.vz) * plain.gz);
                  if (is_fluid(p.kind[j])) {
                    e.plain_fluid_pressure_power += plain_power;
                    e.plain_fluid_compression += compression;
                  } else {
                    e.plain_wall_pressure_power += plain_power;
                    e.plain_wall_compression += compression;
                  }
                });
                e.compression = m_i * particle_i.pressure_ratio * p.density_rate[i];
              }
            },
            impl.scheme);
      },
      impl.kernel);
  return parts;
}

EnergyExchange Simulation::energy_exchange() const {
  const std::vector<EnergyExchange> parts = energy_exchange_by_particle();
  auto total = [&](Real EnergyExchange::*member) {
    return deterministic_sum(parts.size(), [&](std::size_t k) { return parts[k].*member; });
  };
  EnergyExchange sum;
  sum.pressure_power = total(&EnergyExchange::pressure_power);
  sum.plain_fluid_pressure_power = total(&EnergyExchange::plain_fluid_pressure_power);
  sum.plain_fluid_compression = total(&EnergyExchange::plain_fluid_compression);
  sum.plain_wall_pressure_power = total(&EnergyExchange::plain_wall_pressure_power);
  sum.plain_wall_compression = total(&EnergyExchange::plain_wall_compression);
  sum.compression = total(&EnergyExchange::compression);
  return sum;
}

}  // namespace flumelab

namespace flumelab {

// Everything a step reads that an earlier step wrote. The per-evaluation arrays (wall states,
// volumes, p / rho^2, CSPM scratch) are recomputed before they are read, so they are not kept.
void Simulation::save_state(StateWriter& archive) const {
  particles_.for_each_field([&](const FieldDescriptor& d, const auto& array) {
    archive.write_array("particles/" + d.name, array);
  });
  archive.write_value("time", time_);
  archive.write_value("steps", static_cast<std::int64_t>(steps_));
  archive.write_value("last_dt", last_dt_);
  archive.write_value("last_dt_limit", static_cast<std::int32_t>(last_limit_));
  archive.write_value("energy/internal_eq10", internal_eq10_);
  archive.write_value("energy/viscous_dissipation", viscous_dissipation_);
  archive.write_value("energy/wall_work", wall_work_);
  archive.write_value("energy/filter_change", filter_change_);
  archive.write_value("energy/shifting_change", shifting_change_);
  archive.write_value("max_acceleration", max_acceleration_);
  archive.write_value("last_speed", last_speed_);
  archive.write_array("last_shift", std::vector<double>{static_cast<double>(last_shift_.interior),
                                                        static_cast<double>(last_shift_.near_surface),
                                                        static_cast<double>(last_shift_.surface), last_shift_.largest});
  archive.write_array("face_returns", std::vector<std::int64_t>(face_returns_.begin(), face_returns_.end()));
  search_.save_state(archive, "neighbour_search/");
  for (std::size_t b = 0; b < motions_.size(); ++b)
    if (motions_[b]) motions_[b]->save_state(archive, "body_motion/" + std::to_string(b) + "/");
}

void Simulation::load_state(const StateReader& archive) {
  const std::size_t n = particles_.size();
  particles_.for_each_field([&](const FieldDescriptor& d, auto& array) {
    archive.read_array("particles/" + d.name, array, n);
  });
  if (particles_.count(ParticleKind::fluid) != fluid_count_)
    throw StateMismatch("particles/kind: the checkpoint holds " + std::to_string(particles_.count(ParticleKind::fluid)) +
                        " fluid particles, the case " + std::to_string(fluid_count_));
  time_ = archive.read_value<double>("time");
  steps_ = archive.read_value<std::int64_t>("steps");
  last_dt_ = archive.read_value<double>("last_dt");
  last_limit_ = static_cast<TimeStepLimit>(archive.read_value<std::int32_t>("last_dt_limit"));
  internal_eq10_ = archive.read_value<double>("energy/internal_eq10");
  viscous_dissipation_ = archive.read_value<double>("energy/viscous_dissipation");
  wall_work_ = archive.read_value<double>("energy/wall_work");
  // Checkpoints written before stop 41 do not hold the two jumps' sums: they continue from zero.
  filter_change_ = archive.read_value_or<double>("energy/filter_change", 0.0);
  shifting_change_ = archive.read_value_or<double>("energy/shifting_change", 0.0);
  max_acceleration_ = archive.read_value<double>("max_acceleration");
  last_speed_ = archive.read_value<double>("last_speed");
  std::vector<double> shift;
  archive.read_array("last_shift", shift, 4);
  last_shift_ = {static_cast<std::size_t>(shift[0]), static_cast<std::size_t>(shift[1]),
                 static_cast<std::size_t>(shift[2]), shift[3]};
  std::vector<std::int64_t> returns;
  archive.read_array("face_returns", returns, faces_.size());
  face_returns_.assign(returns.begin(), returns.end());
  search_.load_state(archive, "neighbour_search/", n);
  for (std::size_t b = 0; b < motions_.size(); ++b)
    if (motions_[b]) motions_[b]->load_state(archive, "body_motion/" + std::to_string(b) + "/");
  // The bodies' positions are the archive's: the next step moves them before anything reads them.
}

}  // namespace flumelab
