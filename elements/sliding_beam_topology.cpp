// Topology events of SlidingBeam2D (docs/theory.md §T-14): re-referencing of the
// stretched mesh, and the death and birth of outer domains. The node count is fixed;
// what changes is how many elements each domain has (and, at a death or birth, the
// ξ-ranges of the domain and its neighbour). Coordinates keep their ids.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/errors.h"
#include "core/state.h"
#include "elements/sliding_beam2d.h"
#include "elements/stretched_transfer.h"

namespace slidebeam {

std::vector<double> SlidingBeam2D::boundaryXiFor(const std::vector<bool>& live) const {
  const int n = numDomains();
  std::vector<double> len = specXi_;
  for (int i = 0; i < n; ++i)
    if (!live[i]) {
      const int j = i == 0 ? 1 : n - 2;  // the neighbour takes the ξ-range of an empty outer domain
      len[j] += len[i];
      len[i] = 0;
    }
  std::vector<double> b{0.0};
  for (int i = 0; i < n; ++i) b.push_back(live[i] ? b.back() + len[i] : b.back());
  return b;
}

std::vector<double> SlidingBeam2D::nodeXi(const std::vector<double>& b, const std::vector<int>& counts) {
  std::vector<double> xi{b.front()};
  for (std::size_t d = 0; d < counts.size(); ++d) {
    const double x0 = b[d], L = b[d + 1] - b[d];
    const int n = counts[d];
    for (int e = 0; e < n; ++e) xi.push_back(e + 1 == n ? b[d + 1] : x0 + L * (e + 1) / n);
  }
  return xi;
}

void SlidingBeam2D::layOut(const std::vector<double>& b, const std::vector<int>& counts) {
  const std::vector<double> xi = nodeXi(b, counts);
  require(xi.size() == nodes_.size(), "SlidingBeam2D::layOut: the node count changed");
  for (std::size_t j = 0; j < xi.size(); ++j) nodes_[j].xi = xi[j];
  consts_.clear();
  elements_.clear();
  for (int d = 0, e = 0; d < numDomains(); ++d) {
    domains_[d].xi0 = b[d];
    domains_[d].xi1 = b[d + 1];
    domains_[d].firstElement = e;
    domains_[d].numElements = counts[d];
    for (int k = 0; k < counts[d]; ++k, ++e) {
      consts_.push_back(SlidingElementConstants::make(xi[e], xi[e + 1], b[d], b[d + 1]));
      elements_.push_back({e, e + 1, consts_.back().h, d});
    }
  }
  consts4_.clear();
  for (std::size_t e = 0; e + 4 <= consts_.size(); e += 4) consts4_.push_back(packConstants(&consts_[e]));
}

std::vector<int> SlidingBeam2D::balancedCounts(const std::vector<double>& lengths,
                                               const std::vector<bool>& live) const {
  const int n = numDomains(), N = numElements();
  double L = 0;
  for (int i = 0; i < n; ++i) L += live[i] ? lengths[i] : 0.0;
  std::vector<int> c(n, 0);
  std::vector<double> ideal(n, 0.0);
  int sum = 0;
  for (int i = 0; i < n; ++i)
    if (live[i]) {
      ideal[i] = N * lengths[i] / L;
      c[i] = std::max(1, static_cast<int>(std::floor(ideal[i])));
      sum += c[i];
    }
  // Largest remainder: add where the count falls furthest short of its ideal, remove
  // where it exceeds it most (never below one element).
  while (sum != N) {
    int best = -1;
    for (int i = 0; i < n; ++i) {
      if (!live[i] || (sum > N && c[i] <= 1)) continue;
      const double gap = ideal[i] - c[i];
      if (best < 0 || (sum < N ? gap > ideal[best] - c[best] : gap < ideal[best] - c[best])) best = i;
    }
    require(best >= 0, "SlidingBeam2D: more live domains than elements");
    c[best] += sum < N ? 1 : -1;
    sum += sum < N ? 1 : -1;
  }
  return c;
}

void SlidingBeam2D::setRereferencing(const Rereferencing& r) {
  const std::string who = "slidingBeam '" + name() + "'";
  if (!(r.ratio == 0 || r.ratio > 1) || !std::isfinite(r.ratio))
    throw InputError(who + ": remeshRatio must be above 1 (or 0: no re-referencing)");
  const double hbar = (X0_.back() - X0_.front()) / numElements();
  const double death = r.minLength.value_or(hbar), birth = r.birthLength.value_or(2 * hbar);
  if (!(death > 0) || !std::isfinite(death)) throw InputError(who + ": minDomainLength must be positive");
  if (!(birth > death) || !std::isfinite(birth))
    throw InputError(who +
                     ": birthLength must exceed minDomainLength (a domain born shorter than the length at "
                     "which it dies would vanish again at once)");
  reref_ = r;
  deathLength_ = death;
  birthLength_ = birth;
}

void SlidingBeam2D::setMortal(int i, const std::string& by) {
  if (numDomains() < 2 || (i != 0 && i != numDomains() - 1))
    throw InputError(by + ": only an outer domain of a beam with two or more domains may vanish");
  mortal_.at(i) = true;
}

void SlidingBeam2D::requestDeath(int i) {
  require(mortal_.at(i) && alive(i), "SlidingBeam2D::requestDeath: not a live mortal domain");
  deaths_.push_back(i);
}

void SlidingBeam2D::requestBirth(int i, double X, double Xdot) {
  require(mortal_.at(i) && !alive(i), "SlidingBeam2D::requestBirth: not an empty mortal domain");
  births_.push_back({i, X, Xdot});
}

void SlidingBeam2D::pinMesh(const std::string& by) const { pins_.push_back(by); }

double SlidingBeam2D::xiOfMaterial(double X, const Eval& e) const {
  for (int d = 0; d < numDomains(); ++d) {
    if (!alive(d)) continue;
    const double Xa = e.z[boundaryIdx_[d]], Xb = e.z[boundaryIdx_[d + 1]];
    if (X >= Xa && X <= Xb) return domains_[d].xi0 + (X - Xa) / (Xb - Xa) * (domains_[d].xi1 - domains_[d].xi0);
  }
  return std::nan("");
}

double SlidingBeam2D::elementLengthRatio(const Eval& e) const {
  double lo = 1e300, hi = 0;
  for (int i = 0; i < numDomains(); ++i)
    if (alive(i)) {
      const double m = domainLength(i, e) / domains_[i].numElements;
      lo = std::min(lo, m);
      hi = std::max(hi, m);
    }
  return hi / lo;
}

bool SlidingBeam2D::planTopology(const Eval& e) {
  if (!deaths_.empty() || !births_.empty()) return true;
  if (reref_.ratio <= 0 || !pins_.empty() || elementLengthRatio(e) <= reref_.ratio) return false;
  std::vector<double> len(numDomains());
  std::vector<bool> live(numDomains());
  std::vector<int> now(numDomains());
  for (int i = 0; i < numDomains(); ++i) {
    len[i] = domainLength(i, e);
    live[i] = alive(i);
    now[i] = domains_[i].numElements;
  }
  rebalance_ = balancedCounts(len, live) != now;
  return rebalance_;
}

namespace {

std::string countsText(const std::vector<SlidingBeam2D::Domain>& d) {
  std::ostringstream os;
  for (std::size_t i = 0; i < d.size(); ++i) os << (i ? "+" : "") << d[i].numElements;
  return os.str();
}

}  // namespace

void SlidingBeam2D::adaptTopology(const Eval& e, DofMap&, std::vector<std::string>& log) {
  transferPending_ = false;
  if (deaths_.empty() && births_.empty() && !rebalance_) return;
  const int n = numDomains(), N = numElements();
  const std::string who = "slidingBeam '" + name() + "'";
  // The old mesh: each node's material coordinate and its rate under the map (T-60).
  StretchedNodes from;
  for (int m = 0; m <= N; ++m) {
    const Domain& D = domains_[elements_[m == 0 ? 0 : m - 1].domain];
    const int d = elements_[m == 0 ? 0 : m - 1].domain;
    const double w = (nodes_[m].xi - D.xi0) / (D.xi1 - D.xi0);
    const double Xa = e.z[boundaryIdx_[d]], Xb = e.z[boundaryIdx_[d + 1]];
    const double Va = e.zd[boundaryIdx_[d]], Vb = e.zd[boundaryIdx_[d + 1]];
    from.X.push_back(m == 0 ? Xa : (m == N ? Xb : Xa + w * (Xb - Xa)));
    from.Xdot.push_back(Va + w * (Vb - Va));
    from.u.push_back({e.z[index(m, 0)], e.z[index(m, 1)], e.z[index(m, 2)]});
    from.udot.push_back({e.zd[index(m, 0)], e.zd[index(m, 1)], e.zd[index(m, 2)]});
  }
  std::vector<double> X(n + 1), V(n + 1);
  for (int k = 0; k <= n; ++k) {
    X[k] = e.z[boundaryIdx_[k]];
    V[k] = e.zd[boundaryIdx_[k]];
  }
  std::vector<bool> live(n);
  for (int i = 0; i < n; ++i) live[i] = alive(i);
  const std::string before = countsText(domains_);
  std::ostringstream os;
  os.precision(4);
  for (int i : deaths_) {
    const int inner = i == 0 ? 1 : n - 1, outer = outerBoundaryOf(i);
    os.str("");
    os << who << ": domain '" << domains_[i].name << "' vanished at material length " << X[i + 1] - X[i] << " m";
    log.push_back(os.str());
    X[inner] = X[outer];
    V[inner] = V[outer];
    live[i] = false;
  }
  for (const Birth& b : births_) {
    const int inner = b.domain == 0 ? 1 : n - 1;
    X[inner] = b.X;
    V[inner] = b.Xdot;
    live[b.domain] = true;
    os.str("");
    os << who << ": domain '" << domains_[b.domain].name << "' born at material length "
       << std::abs(X[inner] - X[outerBoundaryOf(b.domain)]) << " m";
    log.push_back(os.str());
  }
  deaths_.clear();
  births_.clear();
  rebalance_ = false;
  std::vector<double> len(n);
  for (int i = 0; i < n; ++i) len[i] = X[i + 1] - X[i];
  const std::vector<int> counts = balancedCounts(len, live);
  const std::vector<double> b = boundaryXiFor(live);
  const std::vector<double> xi = nodeXi(b, counts);
  // The new nodes' material coordinates and rates, in the domain each belongs to.
  StretchedNodes to;
  std::vector<int> domainOf;  // of each new element
  for (int d = 0; d < n; ++d) domainOf.insert(domainOf.end(), counts[d], d);
  for (int j = 0; j <= N; ++j) {
    const int d = domainOf[j == 0 ? 0 : j - 1];
    const double w = (xi[j] - b[d]) / (b[d + 1] - b[d]);
    to.X.push_back(j == 0 ? X[0] : (j == N ? X[n] : X[d] + w * (X[d + 1] - X[d])));
    to.Xdot.push_back(V[d] + w * (V[d + 1] - V[d]));
  }
  std::vector<std::array<int, 2>> segments;  // the new nodes of each live domain
  for (int d = 0, j = 0; d < n; j += counts[d++])
    if (counts[d] > 0) segments.push_back({j, j + counts[d]});
  transferStretched(from, to, segments);
  layOut(b, counts);
  nodeValues_.resize(N + 1);
  for (int j = 0; j <= N; ++j)
    for (int c = 0; c < 3; ++c) {
      nodeValues_[j][c] = to.u[j][c];
      nodeValues_[j][3 + c] = to.udot[j][c];
    }
  boundaryValues_.resize(n + 1);
  for (int k = 0; k <= n; ++k) boundaryValues_[k] = {X[k], V[k]};
  transferPending_ = true;
  log.push_back(who + ": elements per domain " + before + " -> " + countsText(domains_));
}

void SlidingBeam2D::transferState(State& s) const {
  if (!transferPending_) return;
  for (int j = 0; j < numNodes(); ++j)
    for (int c = 0; c < 3; ++c) {
      s.z[index(j, c)] = nodeValues_[j][c];
      s.zd[index(j, c)] = nodeValues_[j][3 + c];
    }
  for (int k = 0; k < numBoundaries(); ++k)
    if (mode_[k] == BoundaryMode::Free) {
      s.z[boundaryIdx_[k]] = boundaryValues_[k][0];
      s.zd[boundaryIdx_[k]] = boundaryValues_[k][1];
    }
}

}  // namespace slidebeam
