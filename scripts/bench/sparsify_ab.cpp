// Timing of two versions of sparsify_blocks on a synthetic PPE pattern (120 x 120 jittered
// lattice, pairs within 4 l0, standard kernel, drop radius 2.5 l0): the version in the tree
// ("new") against the one of a given commit ("old"). 2026-12-25: the branch-free variant tried
// in 8e36f3b was slower than 2673f15's (docs/performance.md), and was reverted.
//
//   git show COMMIT:include/mpsflow/ppe/pc_sparsify.hpp \
//     | sed 's/namespace mpsflow {/namespace mpsflow { namespace old_impl {/; s/^} \/\/ namespace mpsflow/}} \/\/ namespace mpsflow/; s/#pragma once//' \
//     | sed 's/struct PcSparsifyResult {/struct PcSparsifyResultOld {/; s/PcSparsifyResult& result/PcSparsifyResultOld\& result/; s/result = PcSparsifyResult{};/result = PcSparsifyResultOld{};/' \
//     > /tmp/old_sparsify.hpp
//   g++ -std=c++20 -O3 -fno-trapping-math -Iinclude -I/tmp scripts/bench/sparsify_ab.cpp -o /tmp/sparsify_ab && /tmp/sparsify_ab
#include "mpsflow/ppe/pc_sparsify.hpp"


#include "old_sparsify.hpp" // made by the commands above

#include <chrono>
#include <cstdio>
#include <random>
#include <cmath>
using namespace mpsflow;
int main() {
  // 2-D lattice 120 x 120 rows, neighbours within 4 l0 (jittered), w = 4/r - 1
  const int nx = 120, ny = 120; const int n = nx*ny;
  std::mt19937 g(1); std::uniform_real_distribution<double> j(-0.15, 0.15);
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) { x[i] = i % nx + j(g); y[i] = i / nx + j(g); }
  std::vector<int> off(1, 0), col; std::vector<double> val;
  for (int i = 0; i < n; ++i) {
    int ix = i % nx, iy = i / nx; double diag = 0; std::size_t dpos = 0; bool placed = false;
    for (int dy = -4; dy <= 4; ++dy) for (int dx = -4; dx <= 4; ++dx) {
      int a = ix + dx, b = iy + dy; if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
      int k = b * nx + a; if (k > i && !placed) { dpos = col.size(); col.push_back(i); val.push_back(0); placed = true; }
      if (k == i) continue;
      double r = std::hypot(x[k]-x[i], y[k]-y[i]); if (r >= 4) continue;
      double w = 4 / r - 1; col.push_back(k); val.push_back(-w); diag += w;
    }
    if (!placed) { dpos = col.size(); col.push_back(i); val.push_back(0); }
    val[dpos] = diag; off.push_back((int)col.size());
  }
  PpePattern<int> a{}; a.n_rows = n; a.first_row = 0; a.n_global = n;
  a.diag_offset = off.data(); a.diag_column = col.data();
  std::vector<int> ooff(n + 1, 0); a.off_offset = ooff.data(); a.off_column = nullptr; a.off_global = nullptr;
  const double drop = 4 / 2.5 - 1;
  for (int rep = 0; rep < 6; ++rep) {
    for (int s = 0; s < 2; ++s) {
      const int v = (s + rep) % 2;  // alternate which version runs first
      PpeBlocks<int> p; auto t0 = std::chrono::steady_clock::now(); long kept = 0;
      for (int it = 0; it < 50; ++it) {
        if (v == 0) { old_impl::PcSparsifyResultOld r; old_impl::sparsify_blocks<int>(a, val.data(), nullptr, drop, p, r); kept += r.kept; }
        else { PcSparsifyResult r; sparsify_blocks<int>(a, val.data(), nullptr, drop, p, r); kept += r.kept; }
      }
      double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%s %.2f ms per call (%ld kept)\n", v ? "new" : "old", dt / 50 * 1e3, kept / 50);
    }
  }
}
