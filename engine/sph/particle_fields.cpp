// Particle storage as a structure of arrays: the name table and the operations over all fields.
#include "engine/sph/particle_fields.hpp"

#include <stdexcept>

namespace flumelab {

const std::vector<FieldDescriptor>& ParticleFields::table() {
  static const std::vector<FieldDescriptor> fields = {
      {"position", "m", 2, FieldRole::state, "particle centre (x, z)"},
      {"velocity", "m/s", 2, FieldRole::state, "velocity (u, w)"},
      {"density", "kg/m^3", 1, FieldRole::state, "density"},
      {"pressure", "Pa", 1, FieldRole::output, "pressure from the equation of state"},
      {"mass", "kg/m", 1, FieldRole::state, "mass per metre of width"},
      {"kind", "", 1, FieldRole::output, "0 fluid, 1 wall, 2 moving wall"},
      {"body", "", 1, FieldRole::state, "boundary body index"},
      {"id", "", 1, FieldRole::output, "stable particle identity"},
      {"reference_position", "m", 2, FieldRole::state, "body particle position at t = 0"},
      {"normal", "", 2, FieldRole::output, "outward unit normal of a boundary particle's wall"},
      {"visibility", "", 1, FieldRole::state, "0 seen by all; 1, 2 a plate's copy seen by its side's water only"},
      {"acceleration", "m/s^2", 2, FieldRole::scratch, "total acceleration"},
      {"density_rate", "kg/m^3/s", 1, FieldRole::scratch, "continuity right-hand side"},
      {"gradient_correction", "", 4, FieldRole::scratch, "CSPM kernel-gradient correction matrix"},
      {"pressure_gradient", "Pa/m", 2, FieldRole::scratch, "pressure gradient (CSPM where on) of the momentum pass"},
      {"internal_energy_rate", "W/m", 1, FieldRole::scratch, "paper eq. 10 times mass"},
      {"viscous_power", "W/m", 1, FieldRole::scratch, "artificial-viscosity power"},
      {"wall_power", "W/m", 1, FieldRole::scratch, "power received from moving walls"},
  };
  return fields;
}

void ParticleFields::resize(std::size_t n) {
  for_each_field([n](const FieldDescriptor&, auto& array) { array.resize(n); });
}

void ParticleFields::add(const Vec& r, const Vec& v, Real rho, Real m, ParticleKind k, std::int32_t body_index,
                         const Vec& wall_normal, std::uint8_t seen_by) {
  const std::size_t n = size();
  resize(n + 1);
  position[n] = r;
  velocity[n] = v;
  density[n] = rho;
  pressure[n] = 0.0;
  mass[n] = m;
  kind[n] = k;
  body[n] = body_index;
  id[n] = static_cast<std::int64_t>(n);
  reference_position[n] = r;
  normal[n] = wall_normal;
  visibility[n] = seen_by;
  acceleration[n] = Vec::Zero();
  density_rate[n] = 0.0;
  gradient_correction[n] = Mat::Identity();
  pressure_gradient[n] = Vec::Zero();
  internal_energy_rate[n] = 0.0;
  viscous_power[n] = 0.0;
  wall_power[n] = 0.0;
}

void ParticleFields::reorder(const std::vector<Index>& order) {
  if (order.size() != size()) throw std::logic_error("ParticleFields::reorder: wrong permutation size");
  for_each_field([&order](const FieldDescriptor&, auto& array) {
    using Array = std::decay_t<decltype(array)>;
    Array sorted(array.size());
    for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = array[order[k]];
    array.swap(sorted);
  });
}

std::size_t ParticleFields::bytes_per_particle() const {
  std::size_t bytes = 0;
  for_each_field([&bytes](const FieldDescriptor&, const auto& array) {
    bytes += sizeof(typename std::decay_t<decltype(array)>::value_type);
  });
  return bytes;
}

std::size_t ParticleFields::count(ParticleKind k) const {
  std::size_t n = 0;
  for (auto kk : kind) n += (kk == k);
  return n;
}

}  // namespace flumelab
