// Particle storage as a structure of arrays; every field is declared once, in the name table.
#pragma once
#include "engine/sph/types.hpp"

#include <string>
#include <vector>

namespace flumelab {

// Values of the `visibility` field.
namespace visibility {
constexpr std::uint8_t everywhere = 0;  // seen from everywhere (walls with water on one side)
constexpr std::uint8_t in_front = 1;    // a plate's copy: seen where (q - r) . n > 0, in front of it
// The same and on the plane through it, (q - r) . n >= 0: one of the two copies of a plate owns that
// plane (water in a slot at a plate particle's own x sees the bar above and below it once).
constexpr std::uint8_t in_front_or_level = 2;
}  // namespace visibility

// Whether a boundary particle of the given visibility is seen from a point at (q - r) . n = side.
inline bool sees_from_side(std::uint8_t seen_by, double side) {
  return (seen_by == visibility::everywhere) | (side > 0.0) | ((seen_by == visibility::in_front_or_level) & (side == 0.0));
}

// Which writers and viewers see a field.
enum class FieldRole { state, output, scratch };

// One row of the name table: the field's name, unit and how to reach its array.
struct FieldDescriptor {
  std::string name;
  std::string unit;
  int components;   // 1 (scalar), 2 (vector), 4 (2x2 matrix)
  FieldRole role;
  std::string description;
};

class ParticleFields {
 public:
  // --- state and outputs (walk them through for_each_field) ---
  std::vector<Vec> position;          // m
  std::vector<Vec> velocity;          // m/s
  std::vector<Real> density;          // kg/m^3
  std::vector<Real> pressure;         // Pa
  std::vector<Real> mass;             // kg (per metre of flume width in 2D)
  std::vector<ParticleKind> kind;     // fluid / wall / moving wall
  std::vector<std::int32_t> body;     // boundary body index (0 for fluid and fixed walls)
  std::vector<std::int64_t> id;       // stable particle identity across reorderings
  std::vector<Vec> reference_position;  // m, position of a body particle at t = 0
  std::vector<Vec> normal;            // unit outward normal of a boundary particle's wall (zero for fluid)
  // Who sees a boundary particle (the `visibility` constants): everyone, or, for the copies of a plate
  // with water on both sides (one copy per side), only the water on its own side.
  std::vector<std::uint8_t> visibility;
  // --- derived each evaluation ---
  std::vector<Vec> acceleration;      // m/s^2
  std::vector<Real> density_rate;     // kg/m^3/s
  std::vector<Mat> gradient_correction;  // CSPM matrix L_i (identity where not applied)
  std::vector<Vec> pressure_gradient;    // Pa/m, L_i sum_j V_j (p_j - p_i) grad W of the momentum pass
  // --- per-particle energy rates (W per metre width), summed deterministically ---
  std::vector<Real> internal_energy_rate;   // paper eq. 10, m_i de_i/dt
  std::vector<Real> viscous_power;          // m_i v_i . a_visc (<= 0 summed over pairs)
  std::vector<Real> wall_power;             // power delivered by moving walls

  std::size_t size() const { return position.size(); }
  void resize(std::size_t n);

  // Appends one particle with the given state; derived fields get neutral values.
  void add(const Vec& r, const Vec& v, Real rho, Real m, ParticleKind k, std::int32_t body_index,
           const Vec& wall_normal = Vec::Zero(), std::uint8_t seen_by = 0);

  // Whether particle j takes part in sums about the point q (sees_from_side).
  bool visible_from(std::size_t j, const Vec& q) const {
    return sees_from_side(visibility[j], (q - position[j]).dot(normal[j]));
  }

  // The name table: every field with its descriptor.
  static const std::vector<FieldDescriptor>& table();

  // Calls visit(descriptor, std::vector<T>&) for each field, in table order.
  template <class Visitor>
  void for_each_field(Visitor&& visit);
  template <class Visitor>
  void for_each_field(Visitor&& visit) const;

  // Applies a permutation: new index k holds the particle that was at order[k].
  void reorder(const std::vector<Index>& order);

  // Bytes of storage per particle (all fields).
  std::size_t bytes_per_particle() const;

  std::size_t count(ParticleKind k) const;
};

template <class Visitor>
void ParticleFields::for_each_field(Visitor&& visit) {
  const auto& t = table();
  std::size_t k = 0;
  visit(t[k++], position);
  visit(t[k++], velocity);
  visit(t[k++], density);
  visit(t[k++], pressure);
  visit(t[k++], mass);
  visit(t[k++], kind);
  visit(t[k++], body);
  visit(t[k++], id);
  visit(t[k++], reference_position);
  visit(t[k++], normal);
  visit(t[k++], visibility);
  visit(t[k++], acceleration);
  visit(t[k++], density_rate);
  visit(t[k++], gradient_correction);
  visit(t[k++], pressure_gradient);
  visit(t[k++], internal_energy_rate);
  visit(t[k++], viscous_power);
  visit(t[k++], wall_power);
}

template <class Visitor>
void ParticleFields::for_each_field(Visitor&& visit) const {
  const_cast<ParticleFields*>(this)->for_each_field(
      [&](const FieldDescriptor& d, auto& array) { visit(d, static_cast<const decltype(array)&>(array)); });
}

}  // namespace flumelab
