// Cell-linked-list neighbour search: binning, stable counting sort and reordering of all fields.
#include "engine/neighbour_search.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flumelab {

NeighbourSearch::NeighbourSearch(const Vec& domain_min, const Vec& domain_max, Real support, Real skin_fraction)
    : origin_(domain_min), extent_max_(domain_max), support_(support), support_squared_(support * support),
      cell_size_(support * (1.0 + skin_fraction)), skin_(support * skin_fraction) {
  if (!(support > 0.0)) throw std::invalid_argument("NeighbourSearch: support must be positive");
  cells_x_ = std::max(1, static_cast<int>(std::ceil((domain_max.x() - domain_min.x()) / cell_size_)));
  cells_z_ = std::max(1, static_cast<int>(std::ceil((domain_max.y() - domain_min.y()) / cell_size_)));
  cell_start_.assign(static_cast<std::size_t>(cells_x_) * cells_z_ + 1, 0);
}

bool NeighbourSearch::contains(const Vec& r) const {
  return r.x() >= origin_.x() && r.y() >= origin_.y() && r.x() <= extent_max_.x() && r.y() <= extent_max_.y();
}

int NeighbourSearch::cell_x(const Vec& r) const {
  const int c = static_cast<int>((r.x() - origin_.x()) / cell_size_);
  return c < 0 ? 0 : (c >= cells_x_ ? cells_x_ - 1 : c);
}

int NeighbourSearch::cell_z(const Vec& r) const {
  const int c = static_cast<int>((r.y() - origin_.y()) / cell_size_);
  return c < 0 ? 0 : (c >= cells_z_ ? cells_z_ - 1 : c);
}

bool NeighbourSearch::update(ParticleFields& particles, bool force) {
  const std::size_t n = particles.size();
  const auto& position = particles.position;
  bool stale = force || position_at_rebuild_.size() != n;
  if (!stale) {
    const Real limit = 0.25 * skin_ * skin_;  // (skin/2)^2
    for (std::size_t i = 0; i < n && !stale; ++i)
      stale = (position[i] - position_at_rebuild_[i]).squaredNorm() > limit;
  }
  if (!stale) return false;

  for (std::size_t i = 0; i < n; ++i) {
    if (!contains(position[i]) || !std::isfinite(position[i].x()) || !std::isfinite(position[i].y())) {
      std::ostringstream message;
      message << "particle " << particles.id[i] << " field position = (" << position[i].x() << ", " << position[i].y()
              << ") left the domain [" << origin_.x() << ", " << extent_max_.x() << "] x [" << origin_.y() << ", "
              << extent_max_.y() << "] m";
      throw std::out_of_range(message.str());
    }
  }

  const std::size_t cells = static_cast<std::size_t>(cells_x_) * cells_z_;
  particle_cell_.resize(n);
  counts_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Index c = cell_z(position[i]) * cells_x_ + cell_x(position[i]);
    particle_cell_[i] = c;
    ++counts_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) counts_[c + 1] += counts_[c];
  cell_start_.assign(counts_.begin(), counts_.end());
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[counts_[particle_cell_[i]]++] = static_cast<Index>(i);

  particles.reorder(order_);
  for (std::size_t k = 0; k < n; ++k) particle_cell_[k] = cell_z(position[k]) * cells_x_ + cell_x(position[k]);
  position_at_rebuild_ = particles.position;
  build_lists(position);
  ++rebuilds_;
  return true;
}

// Two parallel sweeps over the 3 x 3 cell blocks (count, then fill) so the concatenated lists are
// the same for any thread count.
void NeighbourSearch::build_lists(const std::vector<Vec>& position) {
  const long long n = static_cast<long long>(position.size());
  const Real reach = support_ + skin_;
  const Real reach_squared = reach * reach;
  list_offset_.assign(static_cast<std::size_t>(n) + 1, 0);
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    Index count = 0;
    visit_block(position, position[i], particle_cell_[i] % cells_x_, particle_cell_[i] / cells_x_,
                reach_squared, [&](Index j, const Vec&, Real) { count += (j != i); });
    list_offset_[i + 1] = count;
  }
  for (long long k = 0; k < n; ++k) list_offset_[k + 1] += list_offset_[k];
  list_.resize(static_cast<std::size_t>(list_offset_[n]));
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    Index* out = list_.data() + list_offset_[i];
    visit_block(position, position[i], particle_cell_[i] % cells_x_, particle_cell_[i] / cells_x_,
                reach_squared, [&](Index j, const Vec&, Real) {
                  if (j != i) *out++ = j;
                });
  }
}

}  // namespace flumelab
