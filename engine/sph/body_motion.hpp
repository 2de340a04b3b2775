// Prescribed motion of a rigid boundary body (a piston paddle, a moving wall).
#pragma once
#include "engine/sph/state_archive.hpp"
#include "engine/sph/types.hpp"

#include <string>

namespace flumelab {

class Simulation;

class BodyMotion {
 public:
  virtual ~BodyMotion() = default;
  virtual Vec displacement(Real time) const = 0;   // from the body's position at t = 0
  virtual Vec velocity(Real time) const = 0;
  virtual Vec acceleration(Real time) const = 0;
  // Called once per completed step with the new time and the simulation's state at that time
  // (controllers that measure the flow, e.g. wave absorption). No motion keeps the simulation.
  virtual void advance(Real /*time*/, const Simulation& /*simulation*/) {}
  // A motion with memory (a controller) writes it under `prefix` and reads it back on resume.
  virtual void save_state(StateWriter& /*archive*/, const std::string& /*prefix*/) const {}
  virtual void load_state(const StateReader& /*archive*/, const std::string& /*prefix*/) {}
};

}  // namespace flumelab
