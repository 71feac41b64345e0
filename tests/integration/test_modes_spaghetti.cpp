// Modes of the static sliding spaghetti (models/paper/sliding_spaghetti_modes.xml)
// against a second formulation: a BeamGE2D on the same mesh, the centreline held on the
// guide line at every node inside (u2 = 0; sections free to rotate, as in the guide),
// the inner end held axially, under the same weight, solved statically and linearized
// the same way (docs/theory.md §T-12, docs/validation.md "Linearized analysis").
//
// The two models are not the same physics at the opening: the conventional beam holds
// material points, the guide holds whatever material is inside. The static centreline
// has a kink of 0.03 rad at the opening (the sections rotate inside the guide), so axial
// motion of the material there is a first-order difference between them; it vanishes
// when the beam is made axially stiff, which the test shows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "scene/standard_tags.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

// The spaghetti's section (E = 1e7, nu = 0, b = 1, h = 0.2, rho = 1e3) with EA scaled.
std::string section(double axialScale) {
  std::ostringstream s;
  s << "EA=\"" << 2e6 * axialScale << "\" GA=\"5/6*1e7/2*0.2\" EI=\"1e7*0.2^3/12\" rhoA=\"200\" rhoI=\"1e3*0.2^3/12\"";
  return s.str();
}

std::string slidingSpaghetti(int nIn, int nOut, double axialScale) {
  std::ostringstream x;
  x << "<scene name=\"sbf\"><slidingBeam name=\"beam\" " << section(axialScale) << ">\n"
    << "  <domain name=\"inside\" length=\"1\" elements=\"" << nIn << "\"/>\n"
    << "  <domain name=\"outside\" length=\"5\" elements=\"" << nOut << "\"/></slidingBeam>\n"
    << "  <fix name=\"tip_axial\" beam=\"beam\" xi=\"0\" coordinates=\"u1\"/>\n"
    << "  <prismaticGuide name=\"guide\" beam=\"beam\" domain=\"inside\" opening=\"1 0\" direction=\"1 0\"/>\n"
    << "  <distributedLoad name=\"weight\" beam=\"beam\" f2=\"-200\"/>\n"
    << "  <static loadSteps=\"10\"/><eigen modes=\"6\" about=\"rest\"/></scene>\n";
  return x.str();
}

std::string conventionalSpaghetti(int nIn, int nOut, double axialScale) {
  std::ostringstream x;
  x << "<scene name=\"ge\">\n  <beam name=\"beam\" start=\"0 0\" end=\"6 0\" elements=\"" << nIn + nOut << "\" "
    << section(axialScale) << "/>\n"
    << "  <fix name=\"tip_axial\" beam=\"beam\" xi=\"0\" coordinates=\"u1\"/>\n";
  for (int i = 0; i <= nIn; ++i)
    x << "  <fix name=\"guide" << i << "\" beam=\"beam\" xi=\"" << static_cast<double>(i) / nIn
      << "\" coordinates=\"u2\"/>\n";
  x << "  <distributedLoad name=\"weight\" beam=\"beam\" f2=\"-200\"/>\n"
    << "  <static loadSteps=\"10\"/><eigen modes=\"6\" about=\"rest\"/>\n</scene>\n";
  return x.str();
}

std::vector<double> omegas(const std::string& xml) {
  Scene sc = loadSceneText(xml, "spaghetti.xml", {}, allTags());
  std::vector<double> w;
  for (const auto& m : test::modesOf(sc).modes) {
    EXPECT_LT(std::abs(m.lambda.real()), 1e-9 * std::abs(m.lambda)) << "undamped: λ = iω";
    w.push_back(m.lambda.imag());
  }
  EXPECT_EQ(w.size(), 6u);
  return w;
}

double worstRelative(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) d = std::max(d, std::abs(a[k] / b[k] - 1));
  return d;
}

TEST(SpaghettiModes, ShippedModelIsTheSlidingSceneOfThisTest) {
  std::vector<double> shipped;
  for (const auto& m :
       test::modesOf("models/paper/sliding_spaghetti_modes.xml", {{"n_in", "25"}, {"n_out", "125"}, {"modes", "6"}})
           .modes)
    shipped.push_back(m.lambda.imag());
  EXPECT_LT(worstRelative(shipped, omegas(slidingSpaghetti(25, 125, 1))), 1e-9);
}

TEST(SpaghettiModes, SlidingModelEqualsAConventionalBeamOnTheSameMesh) {
  struct Row {
    int nIn;
    double axialScale, diff;
  };
  std::vector<Row> rows;
  for (double axialScale : {1.0, 100.0, 10000.0})
    for (int nIn : {25, 100}) {  // 4 cm and 1 cm elements in both models
      const auto a = omegas(slidingSpaghetti(nIn, 5 * nIn, axialScale));
      const auto b = omegas(conventionalSpaghetti(nIn, 5 * nIn, axialScale));
      rows.push_back({nIn, axialScale, worstRelative(a, b)});
      std::printf(
          "[table] spaghetti modes EA x%g, %d+%d elements: omega_1..6 SBF %.6f %.6f %.6f %.6f %.6f %.6f, "
          "max rel. difference to BeamGE2D %.2e\n",
          axialScale, nIn, 5 * nIn, a[0], a[1], a[2], a[3], a[4], a[5], rows.back().diff);
    }
  // Independent of the mesh: the difference is the models', not the discretizations'.
  for (std::size_t i = 0; i < rows.size(); i += 2) EXPECT_NEAR(rows[i].diff, rows[i + 1].diff, 0.05 * rows[i].diff);
  // At the nominal section axial sliding at the kinked opening differs (first order).
  EXPECT_GT(rows[0].diff, 1e-3);
  // Held axially stiff, the two agree; the remaining 2-4e-5 does not change from
  // EA x 100 to x 1e4 or with the mesh, is halved by the guide-opening term and falls
  // when GA grows (the kink vanishes): the opening region, where the models differ.
  EXPECT_LT(rows[3].diff, 1e-4);
  EXPECT_LT(rows[5].diff, 1e-4);
}

}  // namespace
}  // namespace slidebeam
