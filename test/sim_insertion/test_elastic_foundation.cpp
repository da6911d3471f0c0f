// SPDX-License-Identifier: GPL-2.0-or-later
// The analytic contact (Hertz on the exact shapes, src/sim/insertion) against Simbody's own meshed elastic foundation
// in one situation both can model: a sphere of the tool's rim radius pressed on the flat wall with a known force.
// The two are different laws, so they are compared where they must agree (each carries the push at rest) and where
// their formulas say how they differ (the penetration's ratio and its growth with the force). docs/insertion.md,
// section "The analytic contact against a meshed elastic foundation".
#include <cmath>
#include <cstdio>

#include <Simbody.h>
#include <gtest/gtest.h>

#include <p2pvs/sim/ContactLaw.h>

#include "RigSupport.h"

using namespace p2pvs;
using namespace p2pvs::test;

namespace
{

constexpr double kModulus = 2e10; // Pa, the insertion's default wall (ContactMaterial)
constexpr double kRadius = 0.002; // m, the tool's tip rounding: one tip sphere
constexpr double kPush = 20;      // N, the compliant strategy's push force

// Hertz, inverted: the penetration of a sphere of radius R pressed with F on a flat of modulus E.
double hertzPenetration(double F, double E, double R)
{
  return std::pow(3 * F / (4 * E * std::sqrt(R)), 2.0 / 3.0);
}

// The continuous Winkler foundation of stiffness k (pressure per displacement) under a sphere of radius R pressed
// in by d: the springs inside the cap are compressed by the cap's height there, so F = k V_cap = k pi d^2 (R - d/3).
// Solved for d by Newton's method from the paraboloid's d = sqrt(F / (pi k R)).
double foundationPenetration(double F, double k, double R)
{
  double d = std::sqrt(F / (M_PI * k * R));
  for (int i = 0; i < 20; ++i) {
    const double f = k * M_PI * d * d * (R - d / 3) - F, df = k * M_PI * (2 * d * R - d * d);
    d -= f / df;
  }
  return d;
}

struct Pressed {
  double penetration = 0; //!< m
  double force = 0;       //!< N, the contact's normal force on the sphere, as the contact model reports it
  double speed = 0;       //!< m/s at the end
  int faces = 0;          //!< mesh faces in contact (elastic foundation only)
};

/*
  Simbody's elastic foundation (CompliantContactSubsystem with ContactForceGenerator::ElasticFoundation, found by
  the ContactTrackerSubsystem's sphere-mesh tracker): a brick meshed with square faces of `cell` on its top face at
  z = 0, fixed to ground, coated with a layer of modulus k h and thickness h (Simbody 3.7 takes the stiffness per
  unit area as modulus over thickness, and refuses a mesh without one); a sphere of radius R on a slider along z, pushed
  down with F and damped by a linear damper on the slider (which adds nothing at rest). The sphere's material is a
  billion times stiffer, so the foundation does all the deforming (Simbody combines the two in series).
*/
Pressed pressFoundation(double F, double k, double layer, double R, double halfSide, double cell)
{
  using namespace SimTK;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  ContactTrackerSubsystem tracker(system);
  CompliantContactSubsystem contact(system, tracker);
  contact.adoptForceGenerator(new ContactForceGenerator::ElasticFoundation());

  const double halfThick = 0.25 * halfSide;
  const int resolution = static_cast<int>(std::lround(2 * halfSide / cell)) - 1; // extra vertices on a side
  const PolygonalMesh brick = PolygonalMesh::createBrickMesh(Vec3(halfSide, halfSide, halfThick), resolution);
  const ContactGeometry::TriangleMesh mesh(brick);
  matter.Ground().updBody().addContactSurface(
      Transform(Vec3(0, 0, -halfThick)), ContactSurface(mesh, SimTK::ContactMaterial(k * layer, 0, 0, 0, 0), layer));

  Body::Rigid body(MassProperties(1.0, Vec3(0), UnitInertia(1e-4)));
  body.addContactSurface(
      Transform(), ContactSurface(ContactGeometry::Sphere(R), SimTK::ContactMaterial(1e9 * k * layer, 0, 0, 0, 0)));
  // The slider's axis is its frames' x: turned onto the ground's z.
  const Transform xToZ(Rotation(-Pi / 2, YAxis), Vec3(0));
  MobilizedBody::Slider sphere(matter.Ground(), xToZ, body, xToZ);
  Force::MobilityConstantForce(forces, sphere, 0, -F);
  // Over-damped on the contact's stiffness 2F/d (1e7 to 4e7 N/m): settled within the 30 ms run.
  Force::MobilityLinearDamper(forces, sphere, 0, 5000.0);

  State s = system.realizeTopology();
  sphere.setOneQ(s, 0, R); // touching
  // Fixed steps: the foundation's force has a kink each time a face's centroid crosses the sphere, which makes an
  // error-controlled integrator crawl; 20 us is a tenth of the fastest period (6e3 rad/s at 80 N) and the damper's
  // rate 5000/s times the step is 0.1.
  RungeKutta3Integrator integ(system);
  integ.setFixedStepSize(2e-5);
  TimeStepper ts(system, integ);
  ts.initialize(s);
  ts.stepTo(0.03);
  const State &end = integ.getState();
  system.realize(end, Stage::Dynamics);

  Pressed out;
  out.penetration = R - sphere.getOneQ(end, 0);
  out.speed = std::abs(sphere.getOneU(end, 0));
  for (int i = 0; i < contact.getNumContactForces(end); ++i) {
    const ContactForce &cf = contact.getContactForce(end, i);
    // The force on surface 2, in ground; the sphere is whichever surface is not the ground's mesh.
    const ContactId id = cf.getContactId();
    const Contact &c = tracker.getActiveContacts(end).getContactById(id);
    const double sign =
        tracker.getMobilizedBody(c.getSurface2()).getMobilizedBodyIndex() == sphere.getMobilizedBodyIndex() ? 1.0
                                                                                                            : -1.0;
    out.force += sign * cf.getForceOnSurface2()[1][2];
    if (TriangleMeshContact::isInstance(c)) {
      const TriangleMeshContact &tc = TriangleMeshContact::getAs(c);
      out.faces += static_cast<int>(tc.getSurface1Faces().size() + tc.getSurface2Faces().size());
    }
  }
  return out;
}

/*
  The analytic contact of src/sim/insertion: the InsertionRig with a hemispherical tool of radius R (one tip sphere,
  Hertz with R against the flat wall face), beside the bore, pushed by the wrist's axial spring with F and held.
*/
Pressed pressAnalytic(double F, double R)
{
  InsertionPhysics p;
  p.tool.diameter = 2 * R;
  p.tool.tipRadius = R;
  p.tool.length = 0.05;
  p.tool.mass = 1.0;
  p.material.modulus = kModulus;
  // A wrist soft in rotation, so that the light rod's modes stay slow for the integrator; its centre at the tip, so
  // the push has no moment there.
  p.wrist.stiffness = {10, 10, 10, 2e4, 2e4, 2e4};
  p.wrist.damping = {0.05, 0.05, 0.05, 200, 200, 200};
  // The relaxed tip this far past the face: the wrist then pushes k (travel - d) = F once the tip is d in.
  const double travel = F / p.wrist.stiffness[5] + hertzPenetration(F, kModulus, R);
  InsertionRig rig(p, vpHomogeneousMatrix(), flangeMtool(), flangeForTip(0.1, 0, -0.002));
  EXPECT_TRUE(moveFlange(rig, flangeForTip(0.1, 0, travel), 0.1));
  EXPECT_TRUE(moveFlange(rig, flangeForTip(0.1, 0, travel), 0.2));
  Pressed out;
  const ContactReport c = rig.contact();
  out.penetration = c.maxPenetration;
  out.force = -c.force[2];
  const auto v = rig.toolVelocity();
  out.speed = std::hypot(v[0], v[1], v[2]);
  // The wrist gives back the penetration: what it truly pushes with is k (travel - penetration).
  EXPECT_NEAR(rig.wristWrench().force[2], p.wrist.stiffness[5] * (travel - out.penetration), 1e-3 * F);
  return out;
}

} // namespace

TEST(ElasticFoundation, TheMeshedFoundationAndTheAnalyticHertzCarryThePushAndDifferAsTheirLawsSay)
{
  // The foundation's stiffness from the wall's modulus over a layer as thick as Hertz's contact radius at the push,
  // a = sqrt(R d_H): the depth over which a half-space's stresses under the contact fade. With k = E / a the two
  // laws give, for small d/R,
  //   Hertz       F = 4/3 E sqrt(R) d_H^(3/2),
  //   foundation  F = pi k R d_F^2 = pi E sqrt(R) d_F^2 / sqrt(d_H),
  // hence d_F / d_H = sqrt(4 / (3 pi)) = 0.651 at the push, and under four times the push d grows by 4^(2/3) = 2.52
  // (Hertz) but by 4^(1/2) = 2 (foundation).
  const double dH0 = hertzPenetration(kPush, kModulus, kRadius);
  const double layer = std::sqrt(kRadius * dH0);
  const double k = kModulus / layer;
  const double expectedRatio = std::sqrt(4 / (3 * M_PI));
  ASSERT_NEAR(hertzForce(kModulus, kRadius, dH0), kPush, 1e-9 * kPush) << "the inversion is the contact's own law";

  // The mesh: 10 um square faces (two triangles each) on a 0.6 mm square, 7200 triangles on the pressed face. The
  // foundation's force is a midpoint sum over the faces inside the contact circle of radius a_F = sqrt(2 R d_F);
  // only the faces cut by its rim are in error, by at most k s (a_F s / R) over a band 2 pi a_F wide, so the force
  // is within 4 (s/a_F)^2 of the integral's and the penetration (d ~ F^(1/2)) within half that.
  const double cell = 1e-5, halfSide = 3e-4;
  const double pushes[2] = {kPush, 4 * kPush};
  Pressed ef[2], hz[2];
  double meshTol[2];
  for (int i = 0; i < 2; ++i) {
    const double F = pushes[i];
    SCOPED_TRACE("push " + std::to_string(F) + " N");
    ef[i] = pressFoundation(F, k, layer, kRadius, halfSide, cell);
    hz[i] = pressAnalytic(F, kRadius);
    const double dF = foundationPenetration(F, k, kRadius), dH = hertzPenetration(F, kModulus, kRadius);
    const double aF = std::sqrt(2 * kRadius * dF);
    const double meshTolerance = meshTol[i] = 2 * (cell / aF) * (cell / aF);
    std::printf("push %.0f N: foundation %.3f um (continuum %.3f um, %d faces, force %.3f N); analytic %.3f um "
                "(Hertz %.3f um, force %.3f N); ratio %.4f; mesh tolerance %.2f %%\n",
                F, 1e6 * ef[i].penetration, 1e6 * dF, ef[i].faces, ef[i].force, 1e6 * hz[i].penetration, 1e6 * dH,
                hz[i].force, ef[i].penetration / hz[i].penetration, 100 * meshTolerance);

    // Both at rest, both carry the push (static balance).
    EXPECT_LT(ef[i].speed, 1e-5);
    EXPECT_LT(hz[i].speed, 1e-4);
    EXPECT_NEAR(ef[i].force, F, 0.02 * F);
    EXPECT_NEAR(hz[i].force, F, 0.02 * F);
    EXPECT_GT(ef[i].faces, 100) << "the contact patch must span many faces";
    // Each penetration is its own law's: the analytic one Hertz's at the force it carries (R = r on a flat face, at
    // rest no dissipation), the meshed foundation the continuum's within the mesh's error.
    EXPECT_NEAR(hz[i].penetration, hertzPenetration(hz[i].force, kModulus, kRadius), 0.005 * dH);
    EXPECT_NEAR(ef[i].penetration, dF, (meshTolerance + 0.005) * dF);
  }
  // The ratio the two laws predict at the push, and how each grows under four times the push: within the mesh's
  // error, plus 1 % for the rest (the analytic side's 0.5 %, the small-d/R forms of both laws, d/R ~ 0.3 %).
  std::printf("foundation / analytic at the push %.4f (laws %.4f); growth under 4x: analytic %.4f (4^(2/3) = %.4f), "
              "foundation %.4f (4^(1/2) = 2)\n",
              ef[0].penetration / hz[0].penetration, expectedRatio, hz[1].penetration / hz[0].penetration,
              std::pow(4, 2.0 / 3), ef[1].penetration / ef[0].penetration);
  EXPECT_NEAR(ef[0].penetration / hz[0].penetration, expectedRatio, (meshTol[0] + 0.01) * expectedRatio);
  EXPECT_NEAR(hz[1].penetration / hz[0].penetration, std::pow(4, 2.0 / 3), 0.01 * std::pow(4, 2.0 / 3));
  EXPECT_NEAR(ef[1].penetration / ef[0].penetration, 2.0, (meshTol[0] + meshTol[1] + 0.01) * 2.0);
}
