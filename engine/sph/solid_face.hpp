// Faces fluid must not cross: a fluid particle whose centre is found behind a boundary body's face
// is mirrored back with its velocity relative to the face reflected (specular particle-wall collision).
#pragma once
#include "engine/sph/types.hpp"

#include <string>

namespace flumelab {

// A straight face of a boundary body, as it lies at t = 0; it moves with the body's displacement.
// The fluid is on the normal's side. `along_begin`/`along_end` bound the face along its tangent
// t = (-n_z, n_x) measured from `point`; `depth` is how far behind the face a particle still counts
// as having crossed it (the body's thickness), so that nothing beyond the body is moved.
struct SolidFace {
  std::string name;   // for messages: "paddle"
  int body = 0;       // the boundary body it moves with (0: fixed)
  Vec point = Vec::Zero();
  Vec normal = Vec(1.0, 0.0);
  Real along_begin = 0.0, along_end = 0.0;
  Real depth = 0.0;
};

// Mirrors a particle that is behind the face (within its extent and depth) back in front of it:
// position reflected across the face, the normal part of the velocity relative to the face reversed
// when it points behind. Returns whether the particle was behind the face.
inline bool return_across_face(Vec& position, Vec& velocity, const Vec& face_point, const Vec& normal, Real along_begin,
                               Real along_end, Real depth, const Vec& face_velocity) {
  const Vec offset = position - face_point;
  const Real behind = -offset.dot(normal);
  if (!(behind > 0.0) || behind > depth) return false;
  const Real along = offset.x() * -normal.y() + offset.y() * normal.x();
  if (along < along_begin || along > along_end) return false;
  position += 2.0 * behind * normal;
  const Real approach = (velocity - face_velocity).dot(normal);
  if (approach < 0.0) velocity -= 2.0 * approach * normal;
  return true;
}

}  // namespace flumelab
