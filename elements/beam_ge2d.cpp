#include "elements/beam_ge2d.h"

#include <cmath>

#include "core/autodiff.h"
#include "core/dual.h"
#include "core/errors.h"
#include "core/parallel.h"
#include "core/simd_pack.h"
#include "elements/beam_kernels.h"

namespace slidebeam {

BeamGE2D::BeamGE2D(std::string name, const BeamSection& section, const std::vector<std::array<double, 2>>& points,
                   DofMap& dofs)
    : Beam2D(std::move(name), section), ref_(points) {
  if (points.size() < 2) throw InputError("beam '" + this->name() + "': needs at least two nodes");
  irho_[0] = irho_[1] = section.rhoA;
  irho_[2] = section.rhoI;
  std::vector<double> xi{0.0};
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double dx = points[i][0] - points[i - 1][0], dy = points[i][1] - points[i - 1][1];
    const double h = std::hypot(dx, dy);
    if (!(h > 0))
      throw InputError("beam '" + this->name() + "': nodes " + std::to_string(i - 1) + " and " + std::to_string(i) +
                       " coincide");
    xi.push_back(xi.back() + h);
    beta_.push_back(std::atan2(dy, dx));
    cb_.push_back(dx / h);
    sb_.push_back(dy / h);
    elements_.push_back({static_cast<int>(i) - 1, static_cast<int>(i), h, 0});
  }
  createNodes(dofs, xi);
}

std::vector<std::array<double, 2>> BeamGE2D::mesh(std::array<double, 2> a, std::array<double, 2> b, int n,
                                                  double sweep) {
  require(n >= 1, "BeamGE2D::mesh: n must be >= 1");
  std::vector<std::array<double, 2>> p;
  if (sweep == 0.0) {
    for (int i = 0; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      p.push_back({a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])});
    }
    return p;
  }
  const double c = std::hypot(b[0] - a[0], b[1] - a[1]);
  require(c > 0, "BeamGE2D::mesh: start and end coincide");
  require(std::abs(sweep) < 2 * M_PI, "BeamGE2D::mesh: |sweep| must be below 2π");
  const double dx = (b[0] - a[0]) / c, dy = (b[1] - a[1]) / c;
  const double R = c / (2.0 * std::sin(std::abs(sweep) / 2.0));
  const double sgn = sweep > 0 ? 1.0 : -1.0;
  const double off = sgn * R * std::cos(sweep / 2.0);
  const double cx = 0.5 * (a[0] + b[0]) - dy * off, cy = 0.5 * (a[1] + b[1]) + dx * off;
  const double phi0 = std::atan2(a[1] - cy, a[0] - cx);
  for (int i = 0; i <= n; ++i) {
    const double phi = phi0 + sweep * i / n;
    p.push_back({cx + R * std::cos(phi), cy + R * std::sin(phi)});
  }
  p.front() = a;
  p.back() = b;
  return p;
}

void BeamGE2D::bind(const DofMap& dofs, SparseAssembler& pattern) {
  bindNodes(dofs);
  blocks_.clear();
  elemIdx_.resize(numElements());
  for (int e = 0; e < numElements(); ++e) {
    auto& ix = elemIdx_[e];
    for (int c = 0; c < 3; ++c) {
      ix[c] = index(elements_[e].a, c);
      ix[3 + c] = index(elements_[e].b, c);
    }
    blocks_.push_back(pattern.addBlock(ix));
  }
  chain_.build(elemIdx_);
}

void BeamGE2D::addResidual(const Eval& ev, double* r) const { assembleResidual(ev, r, false); }

bool BeamGE2D::addResidualScale(const Eval& ev, double* scale) const {
  assembleResidual(ev, scale, true);
  return true;
}

void BeamGE2D::assembleResidual(const Eval& ev, double* r, bool magnitudes) const {
  forEachElement4(
      numElements(), 6, buffer_,
      [&](int e0, double* out) {  // four elements in the lanes of Pack4 (core/simd_pack.h)
        Pack4 q[6], qdd[6], re[6];
        chain_.gather(e0, ev.z, &elemIdx_[e0], q);
        chain_.gather(e0, ev.zdd, &elemIdx_[e0], qdd);
        const auto lanes = [&](const std::vector<double>& v) { return Pack4(v[e0], v[e0 + 1], v[e0 + 2], v[e0 + 3]); };
        const Pack4 h(elements_[e0].h, elements_[e0 + 1].h, elements_[e0 + 2].h, elements_[e0 + 3].h);
        const Pack4 beta = lanes(beta_), cb = lanes(cb_), sb = lanes(sb_);
        kernels::geResidual(section_, h, beta, cb, sb, irho_, q, qdd, re);
        Pack4::toLanes(re, 6, out);  // lane-major: scatterGroup reads the Pack4s as they are
      },
      [&](int e, double* re) {
        double q[6], qdd[6];
        gather(e, ev.z, q);
        gather(e, ev.zdd, qdd);
        for (int i = 0; i < 6; ++i) re[i] = 0.0;
        kernels::geResidual(section_, elements_[e].h, beta_[e], cb_[e], sb_[e], irho_, q, qdd, re);
      },
      [&](int e0, const double* re) { chain_.scatterGroup(e0, &elemIdx_[e0], re, r, magnitudes); },
      [&](int e, const double* re) { chain_.scatter(e, elemIdx_[e], re, r, magnitudes); });
}

void BeamGE2D::addJacobian(const Eval& ev, const JacobianCoefficients& c, SparseAssembler& J) const {
  forEachElement(
      numElements(), 36, buffer_,
      [&](int e, double* Je) {
        double q[6], qd[6], qdd[6];
        gather(e, ev.z, q);
        gather(e, ev.zd, qd);
        gather(e, ev.zdd, qdd);
        const double h = elements_[e].h, beta = beta_[e], cb = cb_[e], sb = sb_[e];
        localJacobian<6, Dual<6>>(
            q, qd, qdd, c,
            [&](const auto* x, const auto*, const auto* xdd, auto* r) {
              kernels::geResidual(section_, h, beta, cb, sb, irho_, x, xdd, r);
            },
            Je);
      },
      [&](int e, const double* Je) { J.add(blocks_[e], Je); });
}

ElementEnergy BeamGE2D::energy(const Eval& ev) const {
  ElementEnergy t;
  double q[6], qd[6];
  for (int e = 0; e < numElements(); ++e) {
    gather(e, ev.z, q);
    gather(e, ev.zd, qd);
    const double h = elements_[e].h, m[4] = {h / 3.0, h / 6.0, h / 6.0, h / 3.0};
    t.kinetic += 0.5 * kernels::kronForm(qd, m, irho_, qd);
    double f[6], W, lW;
    kernels::internalForces(section_, h, beta_[e], cb_[e], sb_[e], q, 1.0, f, W, lW);
    t.strain += W;
  }
  return t;
}

std::array<double, 2> BeamGE2D::position(double xi, double u1, double u2, const Eval&) const {
  const int e = elementAt(xi);
  const double s = (xi - nodes_[elements_[e].a].xi) / elements_[e].h;
  const auto& A = ref_[elements_[e].a];
  const auto& B = ref_[elements_[e].b];
  return {A[0] + s * (B[0] - A[0]) + u1, A[1] + s * (B[1] - A[1]) + u2};
}

Attachment BeamGE2D::attachmentAt(double xi) const {
  const int n = nodeAt(xi);
  if (n < 0) throw InputError(typeName() + " '" + name() + "': xi = " + std::to_string(xi) + " is not a node");
  Attachment a;
  for (int c = 0; c < 3; ++c) a.coords[c] = coord(n, c);
  a.c[0] = ref_[n][0];
  a.c[1] = ref_[n][1];
  a.G[0][0] = a.G[1][1] = 1.0;
  a.a0 = beta_[n < numElements() ? n : n - 1];
  a.g[2] = 1.0;
  a.label = typeName() + " '" + name() + "' node " + std::to_string(n);
  return a;
}

}  // namespace slidebeam
