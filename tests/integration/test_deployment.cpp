// Deployment and retrieval through vanishing and appearing domains (docs/theory.md §T-14,
// docs/validation.md "Retrieval to the end" and "Deployment from stowed"): the paper's
// spaghetti retrieved until its tip has entered the guide, the same beam deployed from
// fully stowed, and rigid sliding through births and deaths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "constraints/prescribed_coordinates.h"
#include "constraints/prismatic_guide.h"
#include "core/expression.h"
#include "core/time_function.h"
#include "elements/beam_ge2d.h"
#include "elements/beam_sensor.h"
#include "elements/body_sensor.h"
#include "elements/loads/distributed_load.h"
#include "elements/sliding_beam2d.h"
#include "output/energy_sensor.h"
#include "output/reaction_sensor.h"
#include "solvers/analysis.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

struct RunSpec {
  double ratio = 20, tEnd = 8;
  int nIn = 100, nOut = 500;
  double dt = 5e-4;  // the shipped step [s]
  bool operator<(const RunSpec& o) const {
    return std::tie(ratio, tEnd, nIn, nOut, dt) < std::tie(o.ratio, o.tEnd, o.nIn, o.nOut, o.dt);
  }
};

// The shipped retrieval with the given re-referencing ratio (0: none, today's run), an
// energy sensor and the domains' element counts; each run is made once per test binary.
const RunResult& retrieval(const RunSpec& spec) {
  static std::map<RunSpec, RunResult> cache;
  auto it = cache.find(spec);
  if (it != cache.end()) return it->second;
  Scene sc = test::loadModel("models/paper/sliding_spaghetti.xml", {{"tEnd", test::formatNumber(spec.tEnd)},
                                                                    {"n_in", std::to_string(spec.nIn)},
                                                                    {"n_out", std::to_string(spec.nOut)},
                                                                    {"dt", test::formatNumber(spec.dt)}});
  auto& beam = static_cast<SlidingBeam2D&>(*sc.model.find("beam"));
  SlidingBeam2D::Rereferencing r = beam.rereferencing();
  r.ratio = spec.ratio;
  beam.setRereferencing(r);
  sc.model.addSensor<EnergySensor>("energy");
  for (int d = 0; d < 2; ++d)
    sc.model.addSensor<BeamSensor>("domain" + std::to_string(d), beam, BeamSensor::Where::Domain, d,
                                   std::vector<std::string>{"length", "elements"});
  RunResult res = sc.model.run();
  EXPECT_TRUE(res.ok()) << res.reason;
  return cache.emplace(spec, std::move(res)).first->second;
}

// Time of the last line of the topology log that contains `what`, or -1.
double lastEvent(const RunResult& r, const std::string& what) {
  double t = -1;
  for (const std::string& line : r.counters.topologyLog)
    if (line.find(what) != std::string::npos) std::sscanf(line.c_str(), "t = %lf", &t);
  return t;
}

double maxDiffUntil(const RunResult& a, const RunResult& b, const std::string& col, double tMax) {
  const auto ta = a.sensors.column("t"), va = a.sensors.column(col), vb = b.sensors.column(col);
  double d = 0;
  for (std::size_t i = 0; i < std::min(va.size(), vb.size()) && ta[i] <= tMax; ++i)
    d = std::max(d, std::abs(va[i] - vb[i]));
  return d;
}

TEST(Retrieval, RunsThroughAsTheTipEntersTheGuide) {
  const RunResult& r = retrieval({});
  ASSERT_TRUE(r.ok());
  const double tIn = lastEvent(r, "vanished");
  // The tip's material point reaches the opening about 6.03 s (issue #11): the axial
  // ringing moves it in and out a few times before it stays in.
  EXPECT_GT(tIn, 5.9);
  EXPECT_LT(tIn, 6.1);
  EXPECT_GT(lastEvent(r, "elements per domain"), 4.0);
  const auto t = r.sensors.column("t"), len = r.sensors.column("outside.length"),
             n = r.sensors.column("domain1.elements"), u2 = r.sensors.column("tip.u2");
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > tIn + 1e-9) {  // empty-domain convention: length 0, no elements, never a blank
      ASSERT_EQ(len[i], 0.0) << t[i];
      ASSERT_EQ(n[i], 0.0) << t[i];
      ASSERT_LT(std::abs(u2[i]), 1e-12) << t[i];  // straight, on the guide's line
    }
}

// Inside the guide the beam is a rod pulled at one end: the rigid motion (the tip follows
// the retrieval, u1_tip = u1_end) plus axial vibration. Over a window W the mean of a
// vibration of amplitude A and longest period T = 4L/c is at most A T / (π W).
TEST(Retrieval, OnceInsideTheBeamMovesRigidlyWithTheRetrieval) {
  const RunResult& r = retrieval({});
  const double tIn = lastEvent(r, "vanished"), c = std::sqrt(1e7 / 1e3), T = 4 * 6.0 / c;
  const auto t = r.sensors.column("t"), tip = r.sensors.column("tip.u1"), end = r.sensors.column("retrieval.u1");
  double sum = 0, A = 0;
  int k = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > tIn + 0.05) {
      sum += tip[i] - end[i];
      A = std::max(A, std::abs(tip[i] - end[i]));
      ++k;
    }
  const double W = t.back() - tIn - 0.05;
  ASSERT_GT(k, 1000);
  std::printf("[table] inside the guide: mean(u1_tip - u1_end) %.3e m, amplitude %.3e m, bound A T/(pi W) %.3e m\n",
              sum / k, A, A * T / (M_PI * W));
  EXPECT_LT(std::abs(sum / k), A * T / (M_PI * W));
}

// Every event's energy change is booked in the transfer channel. Across the step of an
// event the balance moves by the steps' own drift (three times the largest of the 20
// steps before) plus what the restart changes in that step's energy identity: it starts
// from consistent accelerations and reactions instead of the recursion's (§T-14.5). That
// part is a discretization effect: measured here, it falls 4-5x when Δt is halved (0.0137
// → 0.0029 J at the event at 5.34 s). A change left out of the account would stay the
// event's whole change at every Δt. So at each event the unbooked change is either within
// 1 % of the event's change and 1e-6 of the energy, or at least halves with Δt. Until
// 5.8 s, before the whip of the short end makes the balance alternate from step to step
// (unresolved in Δt, docs/validation.md), which would hide an event's jump in the steps'
// own drift.
struct EventBalance {
  double t, dE, missed, E;
};
std::vector<EventBalance> eventBalances(const RunResult& r) {
  const auto t = r.sensors.column("t"), bal = r.sensors.column("energy.balance"),
             T = r.sensors.column("energy.kinetic"), W = r.sensors.column("energy.strain");
  std::vector<EventBalance> out;
  for (const std::string& line : r.counters.topologyLog) {
    double te, dE;
    if (std::sscanf(line.c_str(), "t = %lf s: energy change of the event %lf", &te, &dE) != 2) continue;
    const auto i = std::lower_bound(t.begin(), t.end(), te - 1e-9) - t.begin();
    EXPECT_GE(i, 21);
    EXPECT_LT(i + 1, static_cast<long>(t.size()));
    if (i < 21 || i + 1 >= static_cast<long>(t.size())) continue;
    double before = 0;
    for (long j = i - 20; j < i; ++j) before = std::max(before, std::abs(bal[j + 1] - bal[j]));
    out.push_back({te, dE, std::max(0.0, std::abs(bal[i + 1] - bal[i]) - 3 * before), T[i] + W[i]});
  }
  return out;
}

TEST(Retrieval, EnergyBalanceClosesAcrossEveryEvent) {
  const RunResult& r = retrieval({2.5, 5.8});
  const RunResult& fine = retrieval({2.5, 5.8, 100, 500, 2.5e-4});
  const std::vector<EventBalance> ev = eventBalances(r), evFine = eventBalances(fine);
  ASSERT_GE(ev.size(), 3u);
  ASSERT_EQ(ev.size(), evFine.size()) << "the same events at both steps";
  double worst = 0;
  for (std::size_t k = 0; k < ev.size(); ++k) {
    const EventBalance &e = ev[k], &f = evFine[k];
    EXPECT_NEAR(e.t, f.t, 0.01) << "event " << k;
    const bool withinNoise = e.missed <= 0.01 * std::abs(e.dE) + 1e-6 * e.E;
    EXPECT_TRUE(withinNoise || f.missed <= 0.5 * e.missed)
        << "t = " << e.t << " s: unbooked " << e.missed << " J at dt, " << f.missed << " J at dt/2; event " << e.dE
        << " J";
    worst = std::max(worst, e.missed / e.E);
    std::printf("[table] retrieval event at %.4f s: change %.4g J, unbooked %.3g J at dt, %.3g J at dt/2\n", e.t, e.dE,
                e.missed, f.missed);
  }
  std::printf(
      "[table] retrieval to 5.8 s, remeshRatio 2.5: %ld events, transfer energy %.4g J, balance %.4g J, "
      "largest unbooked change at an event %.2e of the energy\n",
      r.counters.topologyEvents, r.counters.transferEnergy, r.sensors.column("energy.balance").back(), worst);
}

// Until 5.8 s the tip moves as in the run without re-referencing, to within that run's
// own mesh dependence: the re-referenced run is a run on another mesh with the same
// mean element length h̄, and the spread of today's results over the meshes from 2h̄ to
// h̄/2 (n = 300, 600, 1200), |u_300 − u_600| + |u_600 − u_1200|, bounds what such a
// change of mesh does (triangle inequality along that ladder; measured at several
// windows, since the whip of the shortening end makes the history sensitive).
TEST(Retrieval, TipUntil5_8sMatchesTheRunWithoutRereferencingWithinTheMeshSpread) {
  const RunResult &with = retrieval({20, 5.8}), &today = retrieval({0, 5.8});
  const RunResult &coarse = retrieval({0, 5.8, 50, 250}), &fine = retrieval({0, 5.8, 200, 1000});
  EXPECT_GT(with.counters.topologyEvents, 0);
  for (double T : {5.0, 5.4, 5.8}) {
    double d = 0, spread = 0;
    for (const char* c : {"tip.u1", "tip.u2"}) {
      d = std::max(d, maxDiffUntil(with, today, c, T));
      spread = std::max(spread, maxDiffUntil(coarse, today, c, T) + maxDiffUntil(today, fine, c, T));
    }
    std::printf("[table] tip until %.1f s: |re-referenced - today| %.3e m, mesh spread %.3e m\n", T, d, spread);
    EXPECT_LT(d, spread) << T;
  }
}

// Halving the ratio changes the result by an amount that converges with the mesh
// (second order, the transfer's order): n = 600 against 1200, until 5.2 s (before the whip).
TEST(Retrieval, HalvedRatioChangesTheResultByAnAmountConvergingWithTheMesh) {
  const double d600 = maxDiffUntil(retrieval({20, 5.2}), retrieval({10, 5.2}), "tip.u2", 5.2);
  const double d1200 = maxDiffUntil(retrieval({20, 5.2, 200, 1000}), retrieval({10, 5.2, 200, 1000}), "tip.u2", 5.2);
  std::printf("[table] tip u2 until 5.2 s, |R20 - R10|: n=600 %.3e m, n=1200 %.3e m, order %.2f\n", d600, d1200,
              std::log2(d600 / d1200));
  EXPECT_LT(d1200, d600);  // measured order 0.8 (docs/validation.md)
}

}  // namespace
}  // namespace slidebeam
namespace slidebeam {
namespace {

// Tip deflection [m] of a clamped BeamGE2D cantilever of length a under the spaghetti's
// weight (-200 N/m), static, 200 elements: the independent second formulation.
double cantileverTip(double a) {
  Model m;
  const BeamSection sec = BeamSection::fromMaterial(1e7, 0.0, 5.0 / 6.0, 1e3, 1.0, 0.2);
  auto& beam = m.add<BeamGE2D>("c", sec, BeamGE2D::mesh({0, 0}, {a, 0}, 200, 0));
  std::vector<PrescribedCoordinates::Item> clamp;
  for (int c = 0; c < 3; ++c) clamp.push_back({beam.coord(0, c), std::make_shared<ConstantFunction>(0.0), "u"});
  m.add<PrescribedCoordinates>("clamp", clamp);
  m.add<DistributedLoad>("w", beam, 0, beam.numElements() - 1, std::array<double, 3>{0, -200, 0}, nullptr);
  m.addSensor<BeamSensor>("tip", beam, BeamSensor::Where::Xi, a, std::vector<std::string>{"u2"});
  StaticOptions o;
  o.loadSteps = 4;
  m.addStatic(o);
  const RunResult r = m.run();
  EXPECT_TRUE(r.ok()) << r.reason;
  return r.sensors.column("tip.u2").back();
}

// Tip deflection of the slowly deployed beam when its overhang is a (linear in time
// between the rows that bracket it).
double deployedTip(const RunResult& r, double a) {
  const auto len = r.sensors.column("outside.length"), u2 = r.sensors.column("tip.u2");
  for (std::size_t i = 1; i < len.size(); ++i)
    if (len[i - 1] < a && len[i] >= a) {
      const double w = (a - len[i - 1]) / (len[i] - len[i - 1]);
      return (1 - w) * u2[i - 1] + w * u2[i];
    }
  ADD_FAILURE() << "overhang " << a << " not reached";
  return 0;
}

RunResult deploy(double v) {
  Scene sc = test::loadModel("models/demos/spaghetti_deploy.xml", {{"v", test::formatNumber(v)},
                                                                   {"n", "120"},
                                                                   {"s_out", "1.5"},
                                                                   {"Ta", "2"},
                                                                   {"dt", "0.01"},
                                                                   {"tEnd", "1.5/v + 2"},
                                                                   {"remesh", "2"},
                                                                   {"clamp", "1"}});
  RunResult r = sc.model.run();
  EXPECT_TRUE(r.ok()) << r.reason;
  return r;
}

// Deployed at 0.05 m/s from stowed through a guide that holds the opening section
// (fixRotation, so that the overhang is a clamped cantilever; the paper's guide lets it
// rotate, which adds θ_open·a, θ_open ≈ M/√(EI·GA)), the beam passes through the static
// cantilever shapes of its overhang. The difference from the clamped BeamGE2D statics is
// the deploying beam's dynamic response and the outside mesh's discretization.
TEST(Deployment, QuasiStaticDeploymentMatchesClampedCantileverStatics) {
  const RunResult slow = deploy(0.05), faster = deploy(0.1);
  EXPECT_GE(slow.counters.topologyEvents, 3);
  for (double a : {0.5, 1.0, 1.4}) {
    const double ref = cantileverTip(a), d05 = std::abs(deployedTip(slow, a) - ref),
                 d10 = std::abs(deployedTip(faster, a) - ref);
    std::printf("[table] overhang %.1f m: static tip %.5e m, deployed at 0.05 m/s differs by %.2e (0.1 m/s: %.2e)\n", a,
                ref, d05 / std::abs(ref), d10 / std::abs(ref));
    EXPECT_LT(d05, 0.02 * std::abs(ref)) << a;
    EXPECT_LT(d05, d10) << a;  // it is the dynamic response: it falls with the speed
  }
}

// The guide carries the beam's weight, 200 N/m over 6 m, while it is pushed out of the
// sleeve (the shipped demo to 2 s, two topology events). The transfer of an event leaves
// the nodes in the sleeve off its line by up to 1.9e-8 m (the strain-conserving rebuild
// (T-61) integrates chords with the old shear and rotation). A restart from there would
// start the trapezoidal rule's parasitic modes in the multipliers (T-33a): the first step
// pulls the nodes back, and the raw normal force goes 6.2e5 N off the weight by 2 s. The
// restart first moves the positions onto the constraints (T-34a); then the force stays
// within 45 N of the weight raw and 63 N filtered (measured: the dynamics of the push's
// ramps and of the overhang) in every row, the rows after the events included.
TEST(Deployment, TheGuideCarriesTheWeightThroughEveryEvent) {
  const auto run = [](bool filtered, bool project) {
    Scene sc = test::loadModel("models/demos/spaghetti_deploy.xml", {{"tEnd", "2"}});
    sc.model.output().filterReactions = filtered;
    auto& dynamic = dynamic_cast<DynamicAnalysis&>(*sc.model.analyses().back());
    dynamic.options().projectOntoConstraints = project;
    sc.model.addSensor<ReactionSensor>("guide", *sc.model.find("guide"), std::vector<std::string>{"normal_force"});
    RunResult r = sc.model.run();
    EXPECT_TRUE(r.ok()) << r.reason;
    return r;
  };
  const auto worstOffTheWeight = [](const RunResult& r) {
    double worst = 0;
    for (double f : r.sensors.column("guide.normal_force")) worst = std::max(worst, std::abs(f + 1200.0));
    return worst;
  };
  const RunResult filtered = run(true, true), raw = run(false, true), unprojected = run(false, false);
  ASSERT_GE(filtered.counters.topologyEvents, 2);
  EXPECT_GT(filtered.counters.projectedViolation, 0.0) << "the transfer must leave the sleeve's line for this test";
  const double f = worstOffTheWeight(filtered), fr = worstOffTheWeight(raw), fu = worstOffTheWeight(unprojected);
  std::printf(
      "[table] deployment demo to 2 s: guide normal force off the weight by at most %.3g N filtered, %.3g N raw, "
      "%.3g N raw without the projection; largest violation projected %.3g m\n",
      f, fr, fu, filtered.counters.projectedViolation);
  EXPECT_LT(f, 100.0);
  EXPECT_LT(fr, 100.0);
  EXPECT_GT(fu, 1e5) << "without the projection the restarts start the modes";
}

// A straight beam sliding freely through the guide at speed v, nothing doing work: births,
// deaths and re-referencings move no energy and no momentum (the fields are linear, the
// transfer exact) and the motion stays the rigid translation, x_tip = x_tip(0) + v t.
RunResult slide(double v, bool stowed) {
  Model m;
  const BeamSection sec = BeamSection::fromMaterial(1e7, 0.0, 5.0 / 6.0, 1e3, 1.0, 0.2);
  const int nIn = stowed ? 60 : 10, nOut = stowed ? 0 : 50;
  auto& b = m.add<SlidingBeam2D>(
      "b", sec, std::vector<SlidingBeam2D::DomainSpec>{{"inside", 1.0, nIn, {}}, {"outside", 5.0, nOut, {}}},
      std::nullopt, stowed ? -5.0 : 0.0, 0.0, 0.0);
  b.addInitialField(
      -1, 0, nullptr,
      std::make_shared<Expression>(test::formatNumber(v), ParameterSet{}, std::vector<std::string>{"xi"}));
  SlidingBeam2D::Rereferencing r;
  r.ratio = 2;
  b.setRereferencing(r);
  m.add<PrismaticGuide>("g", b, 0, FrameSpec::ground(1, 0, 0), PrismaticGuide::Options{});
  m.addSensor<BeamSensor>("tip", b, BeamSensor::Where::Xi, 6.0, std::vector<std::string>{"x", "y"});
  m.addSensor<EnergySensor>("energy");
  m.addSensor<MomentumSensor>("momentum");
  IntegratorOptions o;
  o.dt = 1e-3;
  o.newton.rtol = o.newton.atol = 1e-14;  // the rigid motion is exact up to Newton's tolerance
  m.addDynamic(o, 0.9);
  RunResult res = m.run();
  EXPECT_TRUE(res.ok()) << res.reason;
  return res;
}

void expectRigidSlide(const RunResult& r, double x0, double v) {
  const auto t = r.sensors.column("t"), x = r.sensors.column("tip.x"), y = r.sensors.column("tip.y"),
             T = r.sensors.column("energy.kinetic"), W = r.sensors.column("energy.strain"),
             bal = r.sensors.column("energy.balance"), tr = r.sensors.column("energy.transfer"),
             px = r.sensors.column("momentum.px"), py = r.sensors.column("momentum.py");
  const double T0 = 0.5 * 200 * 6 * v * v, p0 = 200 * 6 * v;  // ρA L v²/2, ρA L v
  for (std::size_t i = 0; i < t.size(); ++i) {
    ASSERT_NEAR(x[i], x0 + v * t[i], 1e-10) << t[i];
    ASSERT_NEAR(y[i], 0.0, 1e-12) << t[i];
    ASSERT_NEAR(T[i], T0, 1e-9 * T0) << t[i];
    ASSERT_NEAR(px[i], p0, 1e-9 * std::abs(p0)) << t[i];
    ASSERT_NEAR(py[i], 0.0, 1e-9 * std::abs(p0)) << t[i];
    ASSERT_NEAR(W[i], 0.0, 1e-9 * T0) << t[i];
    ASSERT_NEAR(tr[i], 0.0, 1e-9 * T0) << t[i];
    ASSERT_NEAR(bal[i], 0.0, 1e-9 * T0) << t[i];
  }
}

TEST(BirthAndDeath, ABeamSlidingOutOfTheGuideIsBornWithoutChange) {
  const RunResult r = slide(5.0, true);
  EXPECT_NE(lastEvent(r, "born"), -1.0);
  EXPECT_GE(r.counters.topologyEvents, 3);
  expectRigidSlide(r, 1.0, 5.0);
}

TEST(BirthAndDeath, ABeamSlidingIntoTheGuideDiesWithoutChange) {
  const RunResult r = slide(-6.0, false);
  EXPECT_NE(lastEvent(r, "vanished"), -1.0);
  expectRigidSlide(r, 6.0, -6.0);
}

}  // namespace
}  // namespace slidebeam
namespace slidebeam {
namespace {

// The rotating deployment from stowed: the outside domain is born on the turning hub
// (guide and drive on a rigid body) and its material length is the pushed length s(t)
// (the boom is axially stiff: to its axial strain), 0 before the birth, never blank.
TEST(Deployment, RotatingBoomIsBornOnTheHubFromStowed) {
  Scene sc = test::loadModel("models/demos/rotating_deployment.xml", {{"stowed", "1"}});
  RunResult r = sc.model.run();
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NE(lastEvent(r, "born"), -1.0);
  EXPECT_GE(r.counters.topologyEvents, 2);
  const auto t = r.sensors.column("t"), len = r.sensors.column("outside.length");
  const double vd = 0.4, Td = 1.0, tBirth = lastEvent(r, "born");
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = t[i] < Td ? vd * (t[i] / 2 - Td / (2 * M_PI) * std::sin(M_PI * t[i] / Td)) : vd * (t[i] - Td / 2);
    ASSERT_TRUE(std::isfinite(len[i]));
    if (t[i] < tBirth + 1e-9)  // the row at an event's time shows the state before it
      ASSERT_EQ(len[i], 0.0) << t[i];
    else
      ASSERT_NEAR(len[i], s, 1e-5) << t[i];
  }
  EXPECT_LT(std::abs(r.counters.transferEnergy), 1e-3);
}

// Element material lengths stay within each beam's ratio in every shipped model with a
// sliding beam: a row may exceed it only at the step that triggers an event (the next
// row is back within), or where the shortest domain is down to one element.
TEST(ShippedModels, ElementMaterialLengthsStayWithinTheRemeshRatio) {
  for (const char* file : {"models/paper/sliding_spaghetti.xml", "models/paper/sliding_spaghetti_static.xml",
                           "models/paper/sliding_spaghetti_modes.xml", "models/paper/sliding_spaghetti_static_path.xml",
                           "models/paper/axial_rod_sbf.xml", "models/paper/axially_moving_beam.xml",
                           "models/demos/spaghetti_deploy.xml", "models/demos/rotating_deployment.xml",
                           "models/demos/vehicle_bridge.xml", "models/benchmarks/moving_load_bridge.xml",
                           "models/benchmarks/travelling_string.xml", "models/benchmarks/travelling_beam_modes.xml"}) {
    Scene sc = test::loadModel(file);
    std::vector<std::pair<const SlidingBeam2D*, std::string>> beams;
    for (const auto& c : sc.model.system().components())
      if (const auto* b = dynamic_cast<const SlidingBeam2D*>(c.get())) {
        beams.push_back({b, "ratio_" + b->name()});
        for (int d = 0; d < b->numDomains(); ++d)
          sc.model.addSensor<BeamSensor>(beams.back().second + "_" + std::to_string(d), *b, BeamSensor::Where::Domain,
                                         d, std::vector<std::string>{"length", "elements"});
      }
    const RunResult r = sc.model.run();
    ASSERT_TRUE(r.ok()) << file << ": " << r.reason;
    for (const auto& [b, prefix] : beams) {
      const double R = b->rereferencing().ratio;
      if (R <= 0) continue;
      std::vector<double> ratio(r.sensors.column("t").size(), 1.0);
      std::vector<bool> single(ratio.size(), false);
      for (std::size_t i = 0; i < ratio.size(); ++i) {
        double lo = 1e300, hi = 0;
        for (int d = 0; d < b->numDomains(); ++d) {
          const std::string c = prefix + "_" + std::to_string(d);
          const double n = r.sensors.column(c + ".elements")[i], l = r.sensors.column(c + ".length")[i];
          if (n == 0) continue;
          lo = std::min(lo, l / n);
          hi = std::max(hi, l / n);
          single[i] = single[i] || n == 1;
        }
        ratio[i] = hi / lo;
      }
      double worst = 0;
      for (std::size_t i = 0; i < ratio.size(); ++i) {
        if (ratio[i] <= R * (1 + 1e-9) || single[i]) continue;
        ASSERT_TRUE(i + 1 < ratio.size() && (ratio[i + 1] <= R || single[i + 1])) << file << " row " << i;
        worst = std::max(worst, ratio[i]);
      }
      std::printf("[table] %s: beam '%s' ratio %.3g, largest ratio before an event %.3g\n", file, b->name().c_str(), R,
                  worst);
    }
  }
}

}  // namespace
}  // namespace slidebeam
