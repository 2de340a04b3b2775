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

namespace {
template <class T>
std::size_t held_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
}  // namespace

std::size_t NeighbourSearch::memory_bytes() const {
  return held_bytes(cell_start_) + held_bytes(particle_cell_) + held_bytes(position_at_rebuild_) +
         held_bytes(order_) + held_bytes(list_offset_) + held_bytes(list_) + held_bytes(counts_);
}

// Two parallel sweeps over the 3 x 3 cell blocks (count, then fill) so the concatenated lists are
// the same for any thread count. The counting sweep is vectorised over the candidate rows.
void NeighbourSearch::build_lists(const std::vector<Vec>& position) {
  const long long n = static_cast<long long>(position.size());
  const Real reach = support_ + skin_;
  const Real reach_squared = reach * reach;
  const Real* xz = position.data()->data();
  list_offset_.assign(static_cast<std::size_t>(n) + 1, 0);
  auto rows = [&](Index i, auto&& visit_row) {
    const Index c = particle_cell_[i];
    const int cx = c % cells_x_, cz = c / cells_x_;
    const int x0 = cx > 0 ? cx - 1 : 0, x1 = cx + 1 < cells_x_ ? cx + 1 : cells_x_ - 1;
    const int z0 = cz > 0 ? cz - 1 : 0, z1 = cz + 1 < cells_z_ ? cz + 1 : cells_z_ - 1;
    for (int z = z0; z <= z1; ++z) visit_row(cell_start_[z * cells_x_ + x0], cell_start_[z * cells_x_ + x1 + 1]);
  };
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    const Real x = xz[2 * i], z = xz[2 * i + 1];
    Index count = 0;
    rows(i, [&](Index begin, Index end) {
#pragma omp simd reduction(+ : count)
      for (Index j = begin; j < end; ++j) {
        const Real dx = x - xz[2 * j], dz = z - xz[2 * j + 1];
        count += static_cast<Index>(dx * dx + dz * dz < reach_squared);
      }
    });
    list_offset_[i + 1] = count - 1;  // less i itself
  }
  for (long long k = 0; k < n; ++k) list_offset_[k + 1] += list_offset_[k];
  // Grow by 10 % headroom, not by the vector's doubling: the lists are the largest array.
  const std::size_t entries = static_cast<std::size_t>(list_offset_[n]);
  if (entries > list_.capacity()) list_.reserve(entries + entries / 10);
  list_.resize(entries);
#pragma omp parallel for schedule(static)
  for (long long k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    const Real x = xz[2 * i], z = xz[2 * i + 1];
    Index* out = list_.data() + list_offset_[i];
    Index count = 0;
    rows(i, [&](Index begin, Index end) {
      for (Index j = begin; j < end; ++j) {
        const Real dx = x - xz[2 * j], dz = z - xz[2 * j + 1];
        if ((dx * dx + dz * dz < reach_squared) & (j != i)) out[count++] = j;
      }
    });
  }
}

}  // namespace flumelab
