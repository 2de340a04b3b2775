// One SPH simulation: particle state, the time step of the paper's algorithm in named phases,
// the energy budget and the guards. The time loop with outputs lives in runner.hpp.
#pragma once
#include "engine/sph/body_motion.hpp"
#include "engine/sph/energy_budget.hpp"
#include "engine/sph/equation_of_state.hpp"
#include "engine/sph/neighbour_search.hpp"
#include "engine/sph/particle_fields.hpp"
#include "engine/sph/phase_timers.hpp"
#include "engine/sph/solid_face.hpp"
#include "engine/sph/solver_settings.hpp"
#include "engine/sph/state_archive.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace flumelab {

struct PassFields;  // fluid_passes.hpp

// Thrown when the state becomes unphysical; the message names time, step, particle and field.
class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Which condition chose the time step.
enum class TimeStepLimit { acoustic, force, viscous, output };

class Simulation {
 public:
  // Takes particles already built (the case layer builds them) and the domain that bounds them.
  Simulation(SolverSettings settings, ParticleFields particles, Vec domain_min, Vec domain_max);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Attaches a prescribed motion to boundary body `body` (> 0).
  void set_body_motion(int body, std::unique_ptr<BodyMotion> motion);
  BodyMotion* body_motion(int body);
  const BodyMotion* body_motion(int body) const;

  // Declares a face no fluid particle may cross (solid_face.hpp): after each step a particle found
  // behind it is mirrored back. Returns how many times that happened, per face, so far.
  void add_solid_face(SolidFace face);
  const std::vector<SolidFace>& solid_faces() const { return faces_; }
  const std::vector<long long>& face_returns() const { return face_returns_; }

  // Advances one step; dt never carries the time past `time_limit`. Returns dt.
  Real step(Real time_limit);

  Real time() const { return time_; }
  long long step_count() const { return steps_; }
  Real last_dt() const { return last_dt_; }
  TimeStepLimit last_dt_limit() const { return last_limit_; }

  const SolverSettings& settings() const { return settings_; }
  Real particle_spacing() const { return settings_.sph.dp_m; }
  const ParticleFields& particles() const { return particles_; }
  const NeighbourSearch& neighbour_search() const { return search_; }
  const TaitEquationOfState& equation_of_state() const { return eos_; }
  Real smoothing_length() const { return h_; }
  Real sound_speed() const { return eos_.sound_speed; }

  // Kernel value / gradient of the configured kernel (probes sample with the solver's kernel).
  Real kernel_value(Real r) const;
  Real kernel_support() const { return 2.0 * h_; }

  // Recomputes pressures of all particles and wall states for the current positions (used after
  // construction and by probes/outputs so they see a consistent state).
  void refresh_derived_state();

  // The Colagrossi-Landrini (Shepard) density filter of paper eqs. 4-5, as the step applies it every
  // sph.density_filter_interval steps: each neighbour's density carried to the particle's height
  // along the hydrostatic state (with sph.hydrostatic_correction), then Shepard-averaged.
  void apply_density_filter();

  EnergyBudget energy() const;
  // The split of the energy's rate of change at the state of the last evaluation (energy_budget.hpp).
  EnergyExchange energy_exchange() const;
  // The same per particle, in the particles' present order (zero for boundary particles): where in
  // the water the energy is exchanged.
  std::vector<EnergyExchange> energy_exchange_by_particle() const;
  const PhaseTimers& timers() const { return timers_; }
  std::size_t fluid_count() const { return fluid_count_; }
  std::size_t boundary_count() const { return particles_.size() - fluid_count_; }
  Real max_fluid_speed() const;
  // The last particle shift: fluid particles inside, near and on the free surface, largest shift.
  struct ShiftCounts {
    std::size_t interior = 0, near_surface = 0, surface = 0;
    Real largest = 0.0;
  };
  ShiftCounts last_shift() const { return last_shift_; }
  // Everything the simulation holds in memory (particle fields, per-evaluation arrays,
  // neighbour search with its Verlet lists), in bytes.
  std::size_t memory_bytes() const;

  // The whole state between two steps (particle fields, time, step count, energy sums, face
  // returns, the neighbour search's ordering, the body motions' memory). A simulation built from
  // the same case that loads it continues to exactly the bits the writer would have reached.
  // load_state throws StateMismatch when the archive belongs to another case.
  void save_state(StateWriter& archive) const;
  void load_state(const StateReader& archive);

 private:
  struct Implementation;
  void prepare_pass(bool update_correction);  // neighbour search, wall states, CSPM matrices
  void run_pass(bool momentum);               // momentum (eqs. 7-8) or continuity (eqs. 2, 10) pass
  // The arrays the pair formulas read, with p / rho^2 from `pressure_ratio`.
  PassFields pass_fields(const std::vector<Real>& pressure_ratio) const;
  void move_bodies(Real time);
  void shift_particles(Real dt);  // particle shifting (particle_shifting.hpp), standing for dt
  void return_particles_across_faces(Real time);
  void check_guards() const;
  Real choose_time_step(Real time_limit);

  SolverSettings settings_;
  ParticleFields particles_;
  NeighbourSearch search_;
  TaitEquationOfState eos_;
  Real h_;
  Vec gravity_;
  std::vector<std::unique_ptr<BodyMotion>> motions_;
  std::unique_ptr<Implementation> implementation_;
  PhaseTimers timers_;
  std::vector<Vec> extrapolated_velocity_;  // velocity each particle presents in pair terms
  std::vector<Real> volume_;                // m / rho of each particle, per evaluation
  std::vector<Real> inverse_density_;       // 1 / rho
  std::vector<Real> pressure_ratio_;        // p / rho^2 (the density filter's scratch between steps)
  std::vector<Real> boundary_flag_;         // 1 for boundary particles, 0 for fluid
  std::vector<Mat> next_correction_;        // CSPM matrices gathered by the continuity pass
  Real last_speed_ = 0.0;                   // largest fluid speed when the time step was chosen
  std::size_t fluid_count_ = 0;
  Real time_ = 0.0;
  long long steps_ = 0;
  Real last_dt_ = 0.0;
  TimeStepLimit last_limit_ = TimeStepLimit::acoustic;
  Real internal_eq10_ = 0.0;
  Real viscous_dissipation_ = 0.0;
  Real wall_work_ = 0.0;
  // Kinetic + potential + internal energy of the fluid in one pass (energy() takes three), taken
  // before and after each density filter and each shift: what they change.
  Real fluid_energy() const;
  Real filter_change_ = 0.0;    // EnergyBudget::filter_change
  Real shifting_change_ = 0.0;  // EnergyBudget::shifting_change
  Real max_acceleration_ = 0.0;
  ShiftCounts last_shift_;
  std::vector<SolidFace> faces_;
  std::vector<long long> face_returns_;
};

}  // namespace flumelab
