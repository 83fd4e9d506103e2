// The 16 muscles' cost as a fraction of one full substep: the standing full model with
// sacrum held (so every run is alike), one substep with and without the MuscleSet, and the
// MuscleSet's apply() alone on a fixed body state, for both solvers.
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "model_files.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/sim/muscle_set.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

namespace {

using test::deleva;

SimulationOptions held() {
  SimulationOptions o;
  o.root_held = true;
  return o;
}

void BM_SubstepWithoutMuscles(benchmark::State& st) {
  Simulation sim(deleva(), held());
  for (auto _ : st)
    if (!sim.step()) st.SkipWithError(sim.stop_message().c_str());
}
BENCHMARK(BM_SubstepWithoutMuscles)->Unit(benchmark::kMicrosecond);

void BM_SubstepWithMuscles(benchmark::State& st) {
  Simulation sim(deleva(), held());
  MuscleSetOptions opt;
  opt.solver = st.range(0) == 0 ? SolverKind::newton_raphson : SolverKind::velocity_integration;
  opt.initial_activation = 0.2;
  MuscleSet muscles(deleva(), opt);
  sim.add_actuator(&muscles);
  for (auto _ : st)
    if (!sim.step()) st.SkipWithError(sim.stop_message().c_str());
  st.SetLabel(st.range(0) == 0 ? "newton_raphson" : "velocity_integration");
}
BENCHMARK(BM_SubstepWithMuscles)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_MuscleSetApply(benchmark::State& st) {
  Simulation sim(deleva(), held());
  MuscleSetOptions opt;
  opt.solver = st.range(0) == 0 ? SolverKind::newton_raphson : SolverKind::velocity_integration;
  opt.initial_activation = 0.2;
  MuscleSet muscles(deleva(), opt);
  BodyCommands cmd;
  cmd.reset(deleva());
  double t = 0;
  for (auto _ : st) {
    cmd.reset(deleva());
    muscles.apply(t, 1e-3, sim.state(), cmd);
    t += 1e-3;
    benchmark::DoNotOptimize(cmd.forces.data());
  }
  st.SetLabel(st.range(0) == 0 ? "newton_raphson" : "velocity_integration");
}
BENCHMARK(BM_MuscleSetApply)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
