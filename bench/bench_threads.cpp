// bench_threads: the default multi-process demo (cases/default.yaml to t = 0.3 s, services over
// ipc) on a machine in three conditions, with three thread settings for the services:
//   conditions: idle; two busy loops (plain spinning threads, one per core of a 2-core machine);
//               another OpenMP job (an in-process dam break at OpenMP's own count, FLOE_THREADS=fixed).
//   settings:   adaptive     the default: the services' ThreadTuner picks the count per step
//               fixed        FLOE_THREADS=fixed: OpenMP's own count, the launcher's short spin-wait
//               passive      FLOE_THREADS=fixed OMP_WAIT_POLICY=PASSIVE
// Each iteration runs the three settings one after the other (the order rotating, three
// iterations: each setting once in each place), so a drift
// of the machine moves all alike. Counters: each setting's median wall seconds and its ratio to
// the best setting of that condition (<setting>_over_best).
#include <benchmark/benchmark.h>
#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

const fs::path kBin = fs::canonical("/proc/self/exe").parent_path();

// Starts argv with the extra environment entries; output to log. Returns the pid.
pid_t start(const std::vector<std::string>& argv, const std::vector<std::string>& env_extra, const fs::path& log) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string kv = *e;
    if (kv.rfind("FLOE_THREADS=", 0) == 0 || kv.rfind("OMP_WAIT_POLICY=", 0) == 0) continue;
    env.push_back(kv);
  }
  env.insert(env.end(), env_extra.begin(), env_extra.end());
  std::vector<char*> a, e;
  for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  for (const auto& s : env) e.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  e.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t pid = -1;
  if (posix_spawn(&pid, a[0], &files, nullptr, a.data(), e.data()) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&files);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Wall seconds of one demo run with the setting's environment; negative if it failed.
double demo_seconds(const std::vector<std::string>& env) {
  const fs::path out = fs::temp_directory_path() / "bench_threads_demo";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = start({(kBin / "floecoupler").string(), "run", std::string(FLOE_SOURCE_DIR) + "/cases/default.yaml",
                           "--set", "run.t_end=0.3", "--out", out.string(), "--overwrite", "--no-progress", "--no-plots"},
                          env, out.string() + ".log");
  if (pid < 0 || wait_for(pid) != 0) return -1.0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The condition's load, running until the object goes out of scope.
class Load {
 public:
  explicit Load(const std::string& condition) {
    if (condition == "busy_loops") {
      for (int k = 0; k < 2; ++k)
        spinners_.emplace_back([this] {
          volatile unsigned long x = 0;
          while (!stop_.load(std::memory_order_relaxed)) x = x + 1;
        });
    } else if (condition == "openmp_job") {
      const fs::path out = fs::temp_directory_path() / "bench_threads_openmp_job";
      job_ = start({(kBin / "floecoupler").string(), "run", std::string(FLOE_SOURCE_DIR) + "/cases/validation/dam_break.yaml",
                    "--in-process", "--set", "run.t_end=1000", "--set", "fluid.tank.lid=true", "--out", out.string(), "--overwrite", "--no-progress",
                    "--no-plots"},
                   {"FLOE_THREADS=fixed"}, out.string() + ".log");  // a plain OpenMP job, spinning
      std::this_thread::sleep_for(std::chrono::seconds(2));  // past its set-up
    }
  }
  ~Load() {
    stop_ = true;
    for (auto& t : spinners_) t.join();
    if (job_ > 0) {
      kill(job_, SIGKILL);
      wait_for(job_);
    }
  }
  // Whether the load still runs (the OpenMP job has not ended on its own).
  bool running() const {
    int status = 0;
    return job_ < 0 || waitpid(job_, &status, WNOHANG) == 0;
  }
  Load(const Load&) = delete;
  Load& operator=(const Load&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> spinners_;
  pid_t job_ = -1;
};

const std::map<std::string, std::vector<std::string>> kSettings = {
    {"adaptive", {}},
    {"fixed", {"FLOE_THREADS=fixed"}},
    {"passive", {"FLOE_THREADS=fixed", "OMP_WAIT_POLICY=PASSIVE"}},
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void run_condition(benchmark::State& state, const std::string& condition) {
  std::map<std::string, std::vector<double>> walls;
  std::vector<std::string> order;
  for (const auto& [name, env] : kSettings) order.push_back(name);
  Load load(condition);
  for (auto _ : state) {
    for (const auto& name : order) {
      const double s = demo_seconds(kSettings.at(name));
      if (s < 0.0) {
        state.SkipWithError(("the demo run failed with setting " + name + "; see /tmp/bench_threads_demo.log").c_str());
        return;
      }
      walls[name].push_back(s);
    }
    std::rotate(order.begin(), order.begin() + 1, order.end());
  }
  if (!load.running()) {
    state.SkipWithError("the OpenMP job ended before the measurements did; see /tmp/bench_threads_openmp_job.log");
    return;
  }
  double best = 1e300;
  for (const auto& [name, v] : walls) best = std::min(best, median(v));
  for (const auto& [name, v] : walls) {
    state.counters[name + "_s"] = median(v);
    state.counters[name + "_over_best"] = median(v) / best;
  }
}

void BM_DemoIdle(benchmark::State& state) { run_condition(state, "idle"); }
void BM_DemoBesideBusyLoops(benchmark::State& state) { run_condition(state, "busy_loops"); }
void BM_DemoBesideAnOpenMPJob(benchmark::State& state) { run_condition(state, "openmp_job"); }

}  // namespace

BENCHMARK(BM_DemoIdle)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_DemoBesideBusyLoops)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_DemoBesideAnOpenMPJob)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();

BENCHMARK_MAIN();
