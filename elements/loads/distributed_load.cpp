#include "elements/loads/distributed_load.h"

#include <algorithm>
#include <array>
#include <map>

#include "core/errors.h"

namespace slidebeam {

DistributedLoad::DistributedLoad(std::string name, const Beam2D& beam, int firstElement, int lastElement,
                                 std::array<double, 3> value, TimeFunctionPtr scale)
    : Load(std::move(name), std::move(scale)), beam_(beam), e0_(firstElement), e1_(lastElement) {
  require(e0_ >= 0 && e1_ < beam.numElements() && e0_ <= e1_, "DistributedLoad: bad element range");
  if (e0_ != 0 || e1_ != beam.numElements() - 1) beam.pinMesh("distributedLoad '" + this->name() + "' on part of it");
  const auto fb = beam.toBeamFrame(value[0], value[1]);
  f_[0] = fb[0];
  f_[1] = fb[1];
  f_[2] = value[2];
}

void DistributedLoad::bind(const DofMap&, SparseAssembler& pattern) {
  blocks_.clear();
  ends_.clear();
  elems_.clear();
  std::map<int, double> fixed;  // coordinate → constant force of the material elements
  struct Summed {
    double inv_l0 = 0;
    std::map<int, double> weights;  // coordinate → Σ (h/2) f_c
  };
  std::map<std::pair<int, int>, Summed> byDomain;  // (X_{i+1}, X_i) → its elements' load
  for (int e = e0_; e <= e1_; ++e) {
    const auto& el = beam_.element(e);
    const auto st = beam_.stretch(e);
    Elem x;
    for (int c = 0; c < 3; ++c) {
      x.idx[c] = beam_.index(el.a, c);
      x.idx[3 + c] = beam_.index(el.b, c);
    }
    x.half = 0.5 * el.h;
    if (st.ia < 0) {  // material element: nodal forces (h/2) f, no tangent
      for (int i = 0; i < 6; ++i)
        if (x.idx[i] >= 0) fixed[x.idx[i]] += x.half * f_[i % 3];
      continue;
    }
    x.idx[6] = st.ia;
    x.idx[7] = st.ib;
    x.inv_l0 = 1.0 / st.l0;
    Summed& dom = byDomain[{st.ia, st.ib}];
    dom.inv_l0 = x.inv_l0;
    for (int i = 0; i < 6; ++i) dom.weights[x.idx[i]] += x.half * f_[i % 3];
    elems_.push_back(x);
    blocks_.push_back(pattern.addBlock(x.idx));
  }
  domains_.clear();
  for (const auto& [key, dom] : byDomain) {
    DomainLoad d;
    d.ia = key.first;
    d.ib = key.second;
    d.inv_l0 = dom.inv_l0;
    for (const auto& [i, w] : dom.weights) {  // ascending: runs of consecutive indices
      if (d.runs.empty() || d.runs.back()[0] + d.runs.back()[1] != i) d.runs.push_back({i, 0});
      ++d.runs.back()[1];
      d.weight.push_back(w);
    }
    domains_.push_back(std::move(d));
  }
  fixedIdx_.clear();
  fixedForce_.clear();
  for (const auto& [i, v] : fixed) {
    fixedIdx_.push_back(i);
    fixedForce_.push_back(v);
  }
  // Range ends strictly inside a sliding beam: the boundary terms.
  auto addEnd = [&](int e, bool atEnd) {
    const auto st = beam_.stretch(e);
    if (st.ia < 0) return;
    const int node = atEnd ? beam_.element(e).b : beam_.element(e).a;
    EndTerm t;
    t.iX = atEnd ? st.ia : st.ib;
    for (int c = 0; c < 3; ++c) t.node[c] = beam_.index(node, c);
    t.sign = atEnd ? 1.0 : -1.0;
    const int ix[4] = {t.iX, t.node[0], t.node[1], t.node[2]};
    t.block = pattern.addBlock(ix);
    ends_.push_back(t);
  };
  if (e0_ > 0) addEnd(e0_, false);
  if (e1_ < beam_.numElements() - 1) addEnd(e1_, true);
}

void DistributedLoad::addResidual(const Eval& ev, double* r) const {
  const double s = factor(ev);
  if (s == 0.0) return;
  const double* z = ev.z;
  for (std::size_t i = 0; i < fixedIdx_.size(); ++i) r[fixedIdx_[i]] -= s * fixedForce_[i];
  // −∂W_ext/∂Q over the stretched elements, W_ext = Σ_e (l/l0)(h/2) f·(q_a + q_b) (T-15),
  // summed per domain (its elements share l = X_{i+1} − X_i and l0).
  for (const DomainLoad& d : domains_) {
    const double phi = s * (z[d.ia] - z[d.ib]) * d.inv_l0;
    double w = 0.0;
    const double* wt = d.weight.data();
    for (const auto& [first, count] : d.runs) {  // contiguous: vectorized
      double* __restrict rr = r + first;
      const double* __restrict zz = z + first;
      for (int k = 0; k < count; ++k) {
        rr[k] -= phi * wt[k];
        w += wt[k] * zz[k];
      }
      wt += count;
    }
    r[d.ia] -= s * w * d.inv_l0;
    r[d.ib] += s * w * d.inv_l0;
  }
  for (const EndTerm& t : ends_)
    for (int c = 0; c < 3; ++c) r[t.iX] += t.sign * s * f_[c] * z[t.node[c]];
}

void DistributedLoad::addJacobian(const Eval& ev, const JacobianCoefficients& jc, SparseAssembler& J) const {
  const double s = factor(ev);
  if (s == 0.0 || jc.k == 0.0) return;
  // elementLoad is linear in Q_e: its tangent is constant and symmetric, written out here
  // (the AD of the same function cost as much as the beam's own at every new matrix):
  // with g_c = s (h/2) f_c / l0, ∂r_c/∂a = ∂r_{3+c}/∂a = −g_c, ∂r_c/∂b = ∂r_{3+c}/∂b = g_c,
  // and the transposed entries in the rows of a and b.
  // The 24 entries of the 8 × 8 block (column-major), four per nodal row: (row, a),
  // (a, row), (row, b), (b, row) with a, b the local slots 6, 7.
  static constexpr auto local = [] {
    std::array<int, 24> l{};
    for (int row = 0, k = 0; row < 6; ++row) {
      l[k++] = row + 8 * 6;
      l[k++] = 6 + 8 * row;
      l[k++] = row + 8 * 7;
      l[k++] = 7 + 8 * row;
    }
    return l;
  }();
  double Je[24];
  std::size_t b = 0;
  for (const Elem& x : elems_) {
    for (int c = 0; c < 3; ++c) {
      const double g = jc.k * s * x.half * f_[c] * x.inv_l0;
      for (int row : {c, 3 + c}) {
        double* e = Je + 4 * row;
        e[0] = e[1] = -g;
        e[2] = e[3] = g;
      }
    }
    J.addEntries(blocks_[b++], local, Je);
  }
  for (const EndTerm& t : ends_) {
    double Jt[16] = {0};
    for (int c = 0; c < 3; ++c) Jt[0 + 4 * (c + 1)] = jc.k * t.sign * s * f_[c];  // row iX, column node c
    J.add(t.block, Jt);
  }
}

}  // namespace slidebeam
