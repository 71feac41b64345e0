#include "elements/loads/distributed_load.h"

#include "core/autodiff.h"
#include "core/errors.h"

namespace slidebeam {
namespace {

// −∂W_ext/∂Q_e for one element, Q_e = (q(6), a, b); phi = l/l0 when stretched.
template <class S>
void elementLoad(const double* f, double h, double l0, bool stretched, double factor, const S* Q, S* r) {
  const S phi = stretched ? S((Q[6] - Q[7]) / l0) : S(1.0 + 0.0 * Q[0]);
  for (int c = 0; c < 3; ++c) {
    r[c] -= factor * phi * 0.5 * h * f[c];
    r[3 + c] -= factor * phi * 0.5 * h * f[c];
  }
  if (!stretched) return;
  S w = 0.0 * Q[0];
  for (int c = 0; c < 3; ++c) w += 0.5 * h * f[c] * (Q[c] + Q[3 + c]);
  r[6] -= factor * w / l0;
  r[7] += factor * w / l0;
}

}  // namespace

DistributedLoad::DistributedLoad(std::string name, const Beam2D& beam, int firstElement, int lastElement,
                                 std::array<double, 3> value, TimeFunctionPtr scale)
    : Load(std::move(name), std::move(scale)), beam_(beam), e0_(firstElement), e1_(lastElement) {
  require(e0_ >= 0 && e1_ < beam.numElements() && e0_ <= e1_, "DistributedLoad: bad element range");
  const auto fb = beam.toBeamFrame(value[0], value[1]);
  f_[0] = fb[0];
  f_[1] = fb[1];
  f_[2] = value[2];
}

void DistributedLoad::gatherElement(int e, const double* v, double* out) const {
  const auto& el = beam_.element(e);
  for (int c = 0; c < 3; ++c) {
    out[c] = v[beam_.index(el.a, c)];
    out[3 + c] = v[beam_.index(el.b, c)];
  }
  const auto st = beam_.stretch(e);
  out[6] = st.ia >= 0 ? v[st.ia] : 0.0;
  out[7] = st.ib >= 0 ? v[st.ib] : 0.0;
}

void DistributedLoad::bind(const DofMap&, SparseAssembler& pattern) {
  blocks_.clear();
  ends_.clear();
  for (int e = e0_; e <= e1_; ++e) {
    const auto& el = beam_.element(e);
    const auto st = beam_.stretch(e);
    int ix[8];
    for (int c = 0; c < 3; ++c) {
      ix[c] = beam_.index(el.a, c);
      ix[3 + c] = beam_.index(el.b, c);
    }
    ix[6] = st.ia;
    ix[7] = st.ib;
    blocks_.push_back(pattern.addBlock(std::span<const int>(ix, st.ia >= 0 ? 8 : 6)));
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
  double Q[8];
  for (int e = e0_; e <= e1_; ++e) {
    gatherElement(e, ev.z, Q);
    const auto st = beam_.stretch(e);
    const bool str = st.ia >= 0;
    double re[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    elementLoad(f_, beam_.element(e).h, st.l0, str, s, Q, re);
    const auto& el = beam_.element(e);
    for (int c = 0; c < 3; ++c) {
      r[beam_.index(el.a, c)] += re[c];
      r[beam_.index(el.b, c)] += re[3 + c];
    }
    if (str) {
      r[st.ia] += re[6];
      r[st.ib] += re[7];
    }
  }
  for (const EndTerm& t : ends_)
    for (int c = 0; c < 3; ++c) r[t.iX] += t.sign * s * f_[c] * ev.z[t.node[c]];
}

void DistributedLoad::addJacobian(const Eval& ev, const JacobianCoefficients& jc, SparseAssembler& J) const {
  const double s = factor(ev);
  if (s == 0.0 || jc.k == 0.0) return;
  double Q[8], zero[8] = {0, 0, 0, 0, 0, 0, 0, 0}, Je[64];
  for (int e = e0_; e <= e1_; ++e) {
    const auto st = beam_.stretch(e);
    if (st.ia < 0) continue;  // constant nodal forces: no tangent
    gatherElement(e, ev.z, Q);
    const double h = beam_.element(e).h, l0 = st.l0;
    localJacobian<8>(Q, zero, zero, jc, [&](const auto* q, const auto*, const auto*, auto* r) {
      elementLoad(f_, h, l0, true, s, q, r);
    }, Je);
    J.add(blocks_[e - e0_], Je);
  }
  for (const EndTerm& t : ends_) {
    double Jt[16] = {0};
    for (int c = 0; c < 3; ++c) Jt[0 + 4 * (c + 1)] = jc.k * t.sign * s * f_[c];  // row iX, column node c
    J.add(t.block, Jt);
  }
}

}  // namespace slidebeam
