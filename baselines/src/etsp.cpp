#include "survplan/baselines/etsp.hpp"

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "survplan/baselines/sequencing.hpp"
#include "survplan/system/error.hpp"

namespace survplan {
namespace {

// Edge (i, j), i < j, of the complete graph as column 1 + index.
struct Edges {
  std::size_t n;
  std::vector<std::pair<std::size_t, std::size_t>> list;
  explicit Edges(std::size_t size) : n(size) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) list.emplace_back(i, j);
  }
  int column(std::size_t i, std::size_t j) const {
    if (i > j) std::swap(i, j);
    // index of (i, j) in the row-by-row list
    return static_cast<int>(i * n - i * (i + 1) / 2 + (j - i - 1)) + 1;
  }
};

// Stoer-Wagner global minimum cut of the weighted graph w (n x n): value and one side.
double minimum_cut(std::vector<double> w, std::size_t n, std::vector<std::size_t>& side) {
  std::vector<std::vector<std::size_t>> members(n);
  for (std::size_t i = 0; i < n; ++i) members[i] = {i};
  std::vector<bool> merged(n, false);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t phase = 1; phase < n; ++phase) {
    std::vector<double> key(n, 0.0);
    std::vector<bool> added(n, false);
    std::size_t prev = 0, last = 0;
    for (std::size_t k = 0; k <= n - phase; ++k) {
      std::size_t pick = n;
      for (std::size_t v = 0; v < n; ++v)
        if (!merged[v] && !added[v] && (pick == n || key[v] > key[pick])) pick = v;
      added[pick] = true;
      prev = last, last = pick;
      for (std::size_t v = 0; v < n; ++v)
        if (!merged[v] && !added[v]) key[v] += w[pick * n + v];
      if (k == n - phase && key[pick] < best) best = key[pick], side = members[pick];
    }
    // merge last into prev
    for (std::size_t v = 0; v < n; ++v) {
      w[prev * n + v] += w[last * n + v];
      w[v * n + prev] = w[prev * n + v];
    }
    merged[last] = true;
    members[prev].insert(members[prev].end(), members[last].begin(), members[last].end());
  }
  return best;
}

struct BranchAndCut {
  const DistanceMatrix& dist;
  Edges edges;
  std::vector<std::size_t> heuristic;
  bool heuristic_given = false;
  int cuts = 0;
  Deadline deadline;

  // Adds sum over the cut delta(S) of x_e >= 2.
  void add_cut(glp_prob* lp, const std::vector<std::size_t>& s) {
    std::vector<bool> in(edges.n, false);
    for (auto v : s) in[v] = true;
    std::vector<int> ind{0};
    std::vector<double> val{0.0};
    for (std::size_t i = 0; i < edges.n; ++i)
      for (std::size_t j = i + 1; j < edges.n; ++j)
        if (in[i] != in[j]) ind.push_back(edges.column(i, j)), val.push_back(1.0);
    const int row = glp_add_rows(lp, 1);
    glp_set_row_bnds(lp, row, GLP_LO, 2.0, 0.0);
    glp_set_mat_row(lp, row, static_cast<int>(ind.size()) - 1, ind.data(), val.data());
    ++cuts;
  }

  // Subtour cuts violated by the current LP solution: every component of its support graph, else a minimum cut
  // below 2.
  int separate(glp_prob* lp) {
    const std::size_t n = edges.n;
    std::vector<double> w(n * n, 0.0);
    for (std::size_t e = 0; e < edges.list.size(); ++e) {
      const double x = glp_get_col_prim(lp, static_cast<int>(e) + 1);
      if (x > 1e-9) {
        const auto [i, j] = edges.list[e];
        w[i * n + j] = w[j * n + i] = x;
      }
    }
    std::vector<int> comp(n, -1);
    int count = 0;
    for (std::size_t s = 0; s < n; ++s) {
      if (comp[s] >= 0) continue;
      std::vector<std::size_t> stack{s};
      comp[s] = count;
      while (!stack.empty()) {
        const auto v = stack.back();
        stack.pop_back();
        for (std::size_t u = 0; u < n; ++u)
          if (comp[u] < 0 && w[v * n + u] > 1e-6) comp[u] = count, stack.push_back(u);
      }
      ++count;
    }
    if (count > 1) {
      for (int c = 0; c < count; ++c) {
        std::vector<std::size_t> s;
        for (std::size_t v = 0; v < n; ++v)
          if (comp[v] == c) s.push_back(v);
        add_cut(lp, s);
      }
      return count;
    }
    std::vector<std::size_t> side;
    if (minimum_cut(w, n, side) < 2.0 - 1e-6) {
      add_cut(lp, side);
      return 1;
    }
    return 0;
  }

  static void callback(glp_tree* tree, void* info) {
    auto* self = static_cast<BranchAndCut*>(info);
    if (self->deadline.expired()) {
      glp_ios_terminate(tree);
      return;
    }
    switch (glp_ios_reason(tree)) {
      case GLP_IROWGEN:
        self->separate(glp_ios_get_prob(tree));
        break;
      case GLP_IHEUR:
        if (!self->heuristic_given) {
          self->heuristic_given = true;
          std::vector<double> x(self->edges.list.size() + 1, 0.0);
          const auto& t = self->heuristic;
          for (std::size_t k = 0; k < t.size(); ++k) x[self->edges.column(t[k], t[(k + 1) % t.size()])] = 1.0;
          glp_ios_heur_sol(tree, x.data());
        }
        break;
      default:
        break;
    }
  }
};

// The tour of a 0/1 solution in which every point has degree 2 and there is one cycle; empty when the solution is
// not one Hamiltonian cycle (an integer point GLPK found without the subtour cuts of the row generation).
std::vector<std::size_t> tour_of(glp_prob* lp, const Edges& edges) {
  const std::size_t n = edges.n;
  std::vector<std::vector<std::size_t>> adj(n);
  for (std::size_t e = 0; e < edges.list.size(); ++e) {
    if (glp_mip_col_val(lp, static_cast<int>(e) + 1) > 0.5) {
      adj[edges.list[e].first].push_back(edges.list[e].second);
      adj[edges.list[e].second].push_back(edges.list[e].first);
    }
  }
  for (const auto& a : adj)
    if (a.size() != 2) return {};
  std::vector<std::size_t> order{0};
  std::vector<char> seen(n, 0);
  seen[0] = 1;
  std::size_t prev = n, cur = 0;
  while (order.size() < n) {
    const std::size_t next = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
    prev = cur, cur = next;
    if (seen[cur]++) return {};  // back at a visited point before all were visited: a subtour
    order.push_back(cur);
  }
  return order;
}

}  // namespace

DistanceMatrix euclidean_distances(const std::vector<Vec3>& p) {
  if (p.size() > kDenseDistances) return DistanceMatrix{p.size(), {}, p, false};
  DistanceMatrix m{p.size(), std::vector<double>(p.size() * p.size()), {}, false};
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) m.d[i * m.n + j] = (p[i] - p[j]).norm();
  return m;
}

DistanceMatrix tsplib_distances(const std::vector<Vec3>& p) {
  if (p.size() > kDenseDistances) return DistanceMatrix{p.size(), {}, p, true};
  DistanceMatrix m{p.size(), std::vector<double>(p.size() * p.size()), {}, true};
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      m.d[i * m.n + j] = std::floor(std::hypot(p[i].x() - p[j].x(), p[i].y() - p[j].y()) + 0.5);
  return m;
}

TspTour held_karp(const DistanceMatrix& dist) {
  const std::size_t n = dist.n;
  if (n == 0 || n > 20) throw InputError(fmt::format("Held-Karp takes 1 to 20 points, got {}", n));
  TspTour out;
  out.optimal = true;
  if (n <= 3) {
    out.order.resize(n);
    std::iota(out.order.begin(), out.order.end(), 0);
    out.length = tour_length(dist, out.order);
    return out;
  }
  // dp[S][j]: shortest path from 0 through the set S of {1..n-1} ending at j in S.
  const std::size_t m = n - 1, full = (std::size_t{1} << m) - 1;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dp((full + 1) * m, inf);
  std::vector<std::uint8_t> from((full + 1) * m, 0);
  for (std::size_t j = 0; j < m; ++j) dp[(std::size_t{1} << j) * m + j] = dist(0, j + 1);
  for (std::size_t s = 1; s <= full; ++s) {
    for (std::size_t j = 0; j < m; ++j) {
      const double here = dp[s * m + j];
      if (!(s >> j & 1) || here == inf) continue;
      for (std::size_t k = 0; k < m; ++k) {
        if (s >> k & 1) continue;
        const std::size_t t = s | (std::size_t{1} << k);
        const double cand = here + dist(j + 1, k + 1);
        if (cand < dp[t * m + k]) dp[t * m + k] = cand, from[t * m + k] = static_cast<std::uint8_t>(j);
      }
    }
  }
  std::size_t last = 0;
  double best = inf;
  for (std::size_t j = 0; j < m; ++j) {
    const double c = dp[full * m + j] + dist(j + 1, 0);
    if (c < best) best = c, last = j;
  }
  std::vector<std::size_t> rev;
  std::size_t s = full, j = last;
  while (s) {
    rev.push_back(j + 1);
    const std::size_t pj = from[s * m + j];
    s &= ~(std::size_t{1} << j);
    j = pj;
  }
  out.order = {0};
  out.order.insert(out.order.end(), rev.rbegin(), rev.rend());
  out.length = tour_length(dist, out.order);
  return out;
}

TspTour solve_tsp(const DistanceMatrix& dist, const Deadline& deadline) {
  const std::size_t n = dist.n;
  if (n <= kHeldKarpMax) return held_karp(dist);
  // The first incumbent; beyond kExactMax, or when the deadline leaves no time for the LP, the answer.
  BranchAndCut search{dist, Edges(0), local_search_tour(dist, deadline.share(0.5)), false, 0, deadline};
  if (n > kExactMax || deadline.expired()) {
    TspTour out;
    out.order = search.heuristic;
    out.length = tour_length(dist, out.order);
    return out;
  }
  search.edges = Edges(n);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  const int cols = static_cast<int>(search.edges.list.size());
  glp_add_cols(lp, cols);
  for (int c = 1; c <= cols; ++c) {
    const auto [i, j] = search.edges.list[static_cast<std::size_t>(c - 1)];
    glp_set_col_kind(lp, c, GLP_BV);
    glp_set_obj_coef(lp, c, dist(i, j));
  }
  glp_add_rows(lp, static_cast<int>(n));
  for (std::size_t v = 0; v < n; ++v) {
    std::vector<int> ind{0};
    std::vector<double> val{0.0};
    for (std::size_t u = 0; u < n; ++u)
      if (u != v) ind.push_back(search.edges.column(u, v)), val.push_back(1.0);
    glp_set_row_bnds(lp, static_cast<int>(v) + 1, GLP_FX, 2.0, 2.0);
    glp_set_mat_row(lp, static_cast<int>(v) + 1, static_cast<int>(ind.size()) - 1, ind.data(), val.data());
  }
  // GLPK's own time limits [ms] stop a long LP solve between the deadline checks.
  const auto milliseconds = [&]() {
    return deadline.limited() ? static_cast<int>(std::min(1e9, std::max(1.0, 1000.0 * deadline.remaining_s())))
                              : std::numeric_limits<int>::max();
  };
  glp_smcp simplex;
  glp_init_smcp(&simplex);
  simplex.msg_lev = GLP_MSG_OFF;
  // Root cutting: re-solve the LP while subtour cuts are violated.
  for (int round = 0; round < 1000 && !deadline.expired(); ++round) {
    simplex.tm_lim = milliseconds();
    if (glp_simplex(lp, &simplex) != 0 || glp_get_status(lp) != GLP_OPT) break;
    if (search.separate(lp) == 0) break;
  }
  if (deadline.expired()) {
    glp_delete_prob(lp);
    TspTour out;
    out.order = search.heuristic;
    out.length = tour_length(dist, out.order);
    out.cuts = search.cuts;
    return out;
  }
  glp_iocp mip;
  glp_init_iocp(&mip);
  mip.msg_lev = GLP_MSG_OFF;
  mip.presolve = GLP_OFF;
  mip.cb_func = &BranchAndCut::callback;
  mip.cb_info = &search;
  mip.mip_gap = 0.0;
  mip.tol_obj = 1e-7;
  // GLPK's rounding heuristic would offer integer points that never met the subtour cuts (a tour with subtours
  // passed as optimal on a 149-point instance); the only heuristic tour is ours, given in the callback.
  mip.sr_heur = GLP_OFF;
  mip.tm_lim = milliseconds();
  const int status = glp_intopt(lp, &mip);
  TspTour out;
  const int mip_status = glp_mip_status(lp);
  if (mip_status == GLP_OPT || mip_status == GLP_FEAS) out.order = tour_of(lp, search.edges);
  out.optimal = !out.order.empty() && status == 0 && mip_status == GLP_OPT;
  if (out.order.empty() || tour_length(dist, out.order) > tour_length(dist, search.heuristic)) {
    out.order = search.heuristic;
    out.optimal = false;
  }
  glp_delete_prob(lp);
  out.length = tour_length(dist, out.order);
  out.cuts = search.cuts;
  return out;
}

}  // namespace survplan
