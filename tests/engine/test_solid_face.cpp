// Tier 1 invariants of the faces fluid may not cross (engine/sph/solid_face.hpp): the mirror is an
// exact reflection (position across the face, normal velocity relative to the face reversed,
// tangential velocity kept), it touches nothing in front of the face or outside its extent, and a
// simulation puts a particle that got behind a wall back in front of it within one step.
#include "engine/sph/simulation.hpp"
#include "engine/sph/solid_face.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace flumelab;

TEST_CASE("A particle behind a face is mirrored back with its relative normal velocity reversed", "[faces]") {
  const Vec point(1.0, 0.0), normal(1.0, 0.0), face_velocity(0.3, 0.0);
  Vec r(0.99, 0.2), v(-0.5, 0.7);
  REQUIRE(return_across_face(r, v, point, normal, 0.0, 1.0, 0.05, face_velocity));
  REQUIRE(r.x() == Approx(1.01).epsilon(1e-14));
  REQUIRE(r.y() == 0.2);
  // relative normal velocity -0.8 becomes +0.8: v_x = 0.3 + 0.8; the tangential part stays.
  REQUIRE(v.x() == Approx(1.1).epsilon(1e-14));
  REQUIRE(v.y() == 0.7);

  // Already leaving the face (relative normal velocity > 0): only the position is mirrored.
  Vec r2(0.98, 0.5), v2(0.4, 0.0);
  REQUIRE(return_across_face(r2, v2, point, normal, 0.0, 1.0, 0.05, face_velocity));
  REQUIRE(r2.x() == Approx(1.02).epsilon(1e-14));
  REQUIRE(v2.x() == 0.4);

  // In front, beyond the depth, or outside the extent along the face: untouched.
  for (Vec q : {Vec(1.001, 0.5), Vec(0.94, 0.5), Vec(0.99, -0.01), Vec(0.99, 1.01)}) {
    Vec rq = q, vq(-1.0, 0.0);
    REQUIRE_FALSE(return_across_face(rq, vq, point, normal, 0.0, 1.0, 0.05, face_velocity));
    REQUIRE(rq == q);
    REQUIRE(vq == Vec(-1.0, 0.0));
  }

  // A slanted face: the reflection keeps the distance to the face and the speed in the face's frame.
  const Vec slant = Vec(1.0, 1.0).normalized();
  Vec r3 = point - 0.01 * slant + 0.1 * Vec(-slant.y(), slant.x()), v3(-0.2, -0.1);
  const Real speed_before = v3.norm();
  REQUIRE(return_across_face(r3, v3, point, slant, -1.0, 1.0, 0.05, Vec::Zero()));
  REQUIRE((r3 - point).dot(slant) == Approx(0.01).epsilon(1e-12));
  REQUIRE(v3.norm() == Approx(speed_before).epsilon(1e-14));
  REQUIRE(v3.dot(slant) > 0.0);
}

TEST_CASE("A fluid particle found among a wall's particles is returned in front of it within a step", "[faces]") {
  // A wall of four columns (first column at x = -dp/2, face at x = 0) and two fluid particles: one
  // pushed in among the wall's first column and moving deeper, one in front.
  const Real dp = 0.02, rho0 = 1000.0, mass = rho0 * dp * dp;
  auto build = [&] {
    ParticleFields p;
    for (int column = 0; column < 4; ++column)
      for (int row = 0; row < 20; ++row)
        p.add(Vec(-(column + 0.5) * dp, (row + 0.5) * dp), Vec::Zero(), rho0, mass, ParticleKind::wall, 0, Vec(1.0, 0.0));
    p.add(Vec(-0.8 * dp, 10.5 * dp), Vec(-0.2, 0.0), rho0, mass, ParticleKind::fluid, 0);
    p.add(Vec(2.5 * dp, 5.5 * dp), Vec::Zero(), rho0, mass, ParticleKind::fluid, 0);
    return p;
  };
  SolverSettings settings;
  settings.sph.dp_m = dp;
  settings.reference_depth_m = 0.4;
  const Vec low(-0.2, -0.2), high(0.3, 0.6);
  // The neighbour search reorders the particles: find the fluid ones by their identity (80, 81).
  auto fluid_x = [](const Simulation& s, std::size_t which) {
    for (std::size_t i = 0; i < s.particles().size(); ++i)
      if (s.particles().id[i] == static_cast<decltype(s.particles().id[i])>(80 + which)) return s.particles().position[i].x();
    return 1e9;
  };

  Simulation without(settings, build(), low, high);
  without.step(1.0);
  Simulation with(settings, build(), low, high);
  SolidFace face;
  face.name = "wall";
  face.point = Vec(-0.5 * dp, 0.0);
  face.normal = Vec(1.0, 0.0);
  face.along_begin = 0.0;
  face.along_end = 20 * dp;
  face.depth = 4 * dp;
  SolidFace flat = face;
  flat.depth = 0.0;
  REQUIRE_THROWS_AS(with.add_solid_face(flat), std::invalid_argument);  // a face without depth
  with.add_solid_face(face);
  with.step(1.0);
  std::printf("particle among the wall's first column after one step: x = %.5f m without the face, %.5f m with it "
              "(first column at %.3f m); returns %lld\n",
              fluid_x(without, 0), fluid_x(with, 0), -0.5 * dp, with.face_returns()[0]);
  REQUIRE(fluid_x(without, 0) < -0.5 * dp);  // nothing else puts it back within a step
  REQUIRE(fluid_x(with, 0) > -0.5 * dp);
  REQUIRE(with.face_returns()[0] == 1);
  REQUIRE(fluid_x(with, 1) == fluid_x(without, 1));  // the particle in front is not touched
}
