// Cell-linked-list neighbour search (Hockney & Eastwood 1988) with Verlet lists (Verlet 1967) that
// owns the cell ordering of all particle fields. Cells are one kernel support plus a skin wide, so
// a particle's neighbours lie in the 3 x 3 block of cells around it; the lists built from those
// blocks stay valid until some particle has moved half the skin.
#pragma once
#include "engine/particle_fields.hpp"

#include <cmath>

#include <vector>

namespace flumelab {

class NeighbourSearch {
 public:
  // domain_min/max bound every particle for the whole run; skin_fraction widens the cells so the
  // ordering stays valid while particles move less than skin/2 (rebuilt automatically after).
  NeighbourSearch(const Vec& domain_min, const Vec& domain_max, Real support, Real skin_fraction = 0.0);

  // Sorts all fields of `particles` by cell when the ordering is stale (or `force`), and records
  // the cell ranges. Returns true if the particles were reordered. Throws std::out_of_range if a
  // particle is outside the domain.
  bool update(ParticleFields& particles, bool force = false);

  // Calls visit(j, r_ij, distance) for every particle j (j may equal i) with |r_i - r_j| < support.
  template <class Visitor>
  void for_each_neighbour(const std::vector<Vec>& position, Index i, Visitor&& visit) const;

  // Verlet list of particle i: every j != i that was closer than support + skin at the last
  // rebuild, in storage order. It holds all of i's neighbours until the next rebuild; entries
  // farther than the support contribute zero through the kernel, so pair loops need no branch.
  const Index* list_begin(Index i) const { return list_.data() + list_offset_[i]; }
  const Index* list_end(Index i) const { return list_.data() + list_offset_[i + 1]; }
  std::size_t list_entries() const { return list_.size(); }

  // Neighbours of an arbitrary point (probes): visit(j, r_pj, distance).
  template <class Visitor>
  void for_each_neighbour_of_point(const std::vector<Vec>& position, const Vec& point, Visitor&& visit) const;

  Real support() const { return support_; }
  Real cell_size() const { return cell_size_; }
  int cells_x() const { return cells_x_; }
  int cells_z() const { return cells_z_; }
  std::size_t rebuild_count() const { return rebuilds_; }
  // Bytes held by the cells, the reordering scratch and the Verlet lists.
  std::size_t memory_bytes() const;
  bool contains(const Vec& r) const;

 private:
  void build_lists(const std::vector<Vec>& position);
  int cell_x(const Vec& r) const;
  int cell_z(const Vec& r) const;
  template <class Visitor>
  void visit_block(const std::vector<Vec>& position, const Vec& centre, int cx, int cz, Real radius_squared,
                   Visitor&& visit) const;

  Vec origin_;
  Vec extent_max_;
  Real support_;
  Real support_squared_;
  Real cell_size_;
  Real skin_;
  int cells_x_ = 0;
  int cells_z_ = 0;
  std::vector<Index> cell_start_;      // size cells + 1
  std::vector<Index> particle_cell_;   // cell of each particle at the last rebuild
  std::vector<Vec> position_at_rebuild_;
  std::vector<Index> order_;           // scratch: permutation
  std::vector<Index> list_offset_;     // size n + 1: where each particle's Verlet list starts
  std::vector<Index> list_;            // Verlet lists, concatenated
  std::vector<Index> counts_;          // scratch
  std::size_t rebuilds_ = 0;
};

template <class Visitor>
void NeighbourSearch::visit_block(const std::vector<Vec>& position, const Vec& centre, int cx, int cz,
                                  Real radius_squared, Visitor&& visit) const {
  const int x0 = cx > 0 ? cx - 1 : 0;
  const int x1 = cx + 1 < cells_x_ ? cx + 1 : cells_x_ - 1;
  const int z0 = cz > 0 ? cz - 1 : 0;
  const int z1 = cz + 1 < cells_z_ ? cz + 1 : cells_z_ - 1;
  for (int z = z0; z <= z1; ++z) {
    const Index begin = cell_start_[z * cells_x_ + x0];
    const Index end = cell_start_[z * cells_x_ + x1 + 1];
    for (Index j = begin; j < end; ++j) {
      const Vec r = centre - position[j];
      const Real d2 = r.squaredNorm();
      if (d2 < radius_squared) visit(j, r, std::sqrt(d2));
    }
  }
}

template <class Visitor>
void NeighbourSearch::for_each_neighbour(const std::vector<Vec>& position, Index i, Visitor&& visit) const {
  const Index c = particle_cell_[i];
  visit_block(position, position[i], c % cells_x_, c / cells_x_, support_squared_, visit);
}

template <class Visitor>
void NeighbourSearch::for_each_neighbour_of_point(const std::vector<Vec>& position, const Vec& point,
                                                  Visitor&& visit) const {
  if (!contains(point)) return;
  visit_block(position, point, cell_x(point), cell_z(point), support_squared_, visit);
}

}  // namespace flumelab
