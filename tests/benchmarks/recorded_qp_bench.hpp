// Google Benchmark body shared by the recorded-QP benchmarks: the solver on a recorded sequence.
#pragma once

#include <benchmark/benchmark.h>

#include <vector>

#include "passid/qp/solver.hpp"

namespace passid::bench {

/// Solves the sequence `qps` in order, warm-started from the previous tick as in the controller
/// (st.range(0) = 1) or cold (0); counter `iterations` (dual iterations per solve). A QP that
/// does not solve Optimal ends the benchmark with an error.
inline void solveRecordedQps(benchmark::State& st, const std::vector<qp::Problem>& qps) {
  const bool warm = st.range(0) == 1;
  qp::Solver solver;
  qp::Settings settings;
  qp::Problem live = qps.front();
  solver.solve(live, settings);
  std::size_t k = 0;
  double iterations = 0.0;
  long n = 0;
  for (auto _ : st) {
    st.PauseTiming();
    live = qps[k];
    st.ResumeTiming();
    settings.warm_start = warm;
    if (solver.solve(live, settings) != qp::Status::Optimal) {
      st.SkipWithError("recorded QP not solved");
      break;
    }
    iterations += solver.result().iterations;
    ++n;
    k = (k + 1) % qps.size();
  }
  st.counters["iterations"] = n ? iterations / n : 0.0;
}

}  // namespace passid::bench
