// Campaign benchmark (issue 7 "Benchmark"): realizations per minute, the 1 → 2 thread speed-up, peak RSS at
// 100 and at 10 000 realizations (each measured in its own child process), and the database size per
// realization. Two campaigns:
//  - `merchant` (the default): the README's default campaign examples/merchant_campaign_reduced.toml (strip modal
//    model, 20-minute realizations, 4 outputs), the subset of its realizations of shard 0/N (N = 6: 43 of 258),
//    timed at 1 and at 2 threads; db size per realization;
//  - `sphere`: the WAMIT sphere in heave (global Cummins model), tiny realizations, for the peak RSS at 100 and
//    at 10 000 realizations (and its own timing).
// Prints figures; never a timed test.
//
//   bench_campaign [merchant [N=6]]
//   bench_campaign sphere [realizations_for_timing=240] [duration_s=600]
//   bench_campaign memory      (the peak RSS at 100 and at 10 000 realizations only)

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "seaway/engine/campaign/campaign.hpp"
#include "seaway/engine/campaign/campaign_runner.hpp"

namespace {

const std::string dir = std::filesystem::temp_directory_path() / ("seaway_bench_campaign_" + std::to_string(getpid()));

std::string campaign_text(int realizations_per_state, double duration) {
  std::ofstream(dir + "/body.txt") << "modes heave\nmass 267898.1\nstiffness 3 3 788943.74\n";
  std::ostringstream t;
  t << "name = \"bench\"\n[vessel]\nwamit = \"" << SEAWAY_DATA_DIR << "/reference/wamit_sphere/sphere\"\n"
    << "mass_file = \"body.txt\"\n[seas]\n"
    << "[[seas.states]]\nhs = 1.0\ntz = 5.0\nprobability = 0.5\n"
    << "[[seas.states]]\nhs = 2.0\ntz = 6.0\nprobability = 0.35\n"
    << "[[seas.states]]\nhs = 3.5\ntz = 7.0\nprobability = 0.15\n"
    << "[headings]\nvalues = [0]\n[simulation]\nduration = " << duration << "\ndt = 0.05\nramp = 20\ntransient = 10\n"
    << "realizations = " << realizations_per_state << "\nseed = 1\n[responses]\n"
    << "outputs = [\"heave\", \"heave_velocity\", \"heave_acceleration\"]\n"
    << "[[responses.fatigue]]\noutput = \"heave\"\nstress_factor = 20\n"
    << "[long_term]\nbootstrap = 10\npeak_model = \"rayleigh\"\n";
  return t.str();
}

struct Measure {
  double seconds = 0;
  long long realizations = 0;
  double db_bytes = 0;
  int peak_parallel = 0;
};

Measure run_spec(const seaway::engine::CampaignSpec& spec, int threads, const std::string& name, bool results,
                 std::int64_t shards = 1) {
  const auto plan = seaway::engine::expand_campaign(spec);
  seaway::engine::RunOptions options;
  options.db_path = dir + "/" + name + ".db";
  options.threads = threads;
  options.force_new = true;
  options.results = results;
  options.shard_count = shards;
  std::ostringstream progress;
  const auto summary = seaway::engine::run_campaign(spec, plan, options, progress);
  Measure m;
  m.seconds = summary.seconds;
  m.realizations = summary.ran;
  m.peak_parallel = summary.peak_parallel;
  m.db_bytes = static_cast<double>(std::filesystem::file_size(options.db_path));
  for (const char* suffix : {"-wal"}) {
    if (std::filesystem::exists(options.db_path + suffix))
      m.db_bytes += double(std::filesystem::file_size(options.db_path + suffix));
  }
  return m;
}

Measure run(int realizations_per_state, double duration, int threads, const std::string& name, bool results = true) {
  return run_spec(seaway::engine::parse_campaign(campaign_text(realizations_per_state, duration), "bench.toml", dir),
                  threads, name, results);
}

// Runs `job` in a child process; returns its peak RSS [MB] and the Measure it wrote to a pipe.
double child_cpu_seconds = 0;  // user + system CPU time of the last child [s]

template <class Job>
std::pair<double, Measure> in_child(Job job) {
  int fd[2];
  if (pipe(fd) != 0) return {0, {}};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const Measure m = job();
    if (write(fd[1], &m, sizeof m) != static_cast<ssize_t>(sizeof m)) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  Measure m;
  if (read(fd[0], &m, sizeof m) != static_cast<ssize_t>(sizeof m)) std::cerr << "child failed\n";
  close(fd[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  child_cpu_seconds = double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec) +
                      double(usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_stime.tv_usec);
  return {static_cast<double>(usage.ru_maxrss) / 1024.0, m};
}

// The machine's own parallelism at this moment (other jobs share it): two independent busy threads.
void machine_control() {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 1) load[0] = -1;
  std::printf("load average %.2f\n", load[0]);
  const auto busy = [] {
    volatile double s = 0;
    for (long i = 0; i < 100000000; ++i) s = s + 1e-9 * double(i % 7);
  };
  const auto t0 = std::chrono::steady_clock::now();
  busy();
  const auto t1 = std::chrono::steady_clock::now();
  std::thread other(busy);
  busy();
  other.join();
  const auto t2 = std::chrono::steady_clock::now();
  std::printf("machine: two independent busy threads run %.2fx faster than one after the other\n",
              2 * std::chrono::duration<double>(t1 - t0).count() / std::chrono::duration<double>(t2 - t1).count());
}

int merchant(std::int64_t shards) {
  const auto spec =
      seaway::engine::read_campaign_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_campaign_reduced.toml");
  std::printf(
      "campaign benchmark: examples/merchant_campaign_reduced.toml (strip modal model, %zu outputs, %g s "
      "realizations, dt %g s), shard 0/%lld of its realizations\n",
      spec.outputs.size(), spec.duration, spec.dt, static_cast<long long>(shards));
  machine_control();
  const auto [rss1, one] = in_child([&] { return run_spec(spec, 1, "merchant1", true, shards); });
  const double cpu1 = child_cpu_seconds;
  const auto [rss2, two] = in_child([&] { return run_spec(spec, 2, "merchant2", true, shards); });
  const double cpu2 = child_cpu_seconds;
  const double rate1 = 60.0 * double(one.realizations) / one.seconds,
               rate2 = 60.0 * double(two.realizations) / two.seconds;
  std::printf("1 thread : %8.1f realizations/min (%lld in %.2f s)\n", rate1, one.realizations, one.seconds);
  std::printf("2 threads: %8.1f realizations/min (%lld in %.2f s)\n", rate2, two.realizations, two.seconds);
  std::printf("speed-up 1 -> 2 threads: %.2fx (required >= 1.8x)\n", rate2 / rate1);
  std::printf("realizations simulated at the same time, at most: %d (1 thread), %d (2 threads)\n", one.peak_parallel,
              two.peak_parallel);
  std::printf("db size per realization: %.1f kB\n", one.db_bytes / double(one.realizations) / 1024.0);
  std::printf("peak RSS (model, references, run, results): %.1f MB (1 thread), %.1f MB (2 threads)\n", rss1, rss2);
  std::printf("CPU time of the whole child (model and references included): %.1f s (1 thread), %.1f s (2 threads)\n",
              cpu1, cpu2);
  std::filesystem::remove_all(dir);
  return 0;
}

// Flat memory (issue 7 "Benchmark"): peak RSS of the sphere campaign with short (60 s) realizations at 102 and at
// 10 002 realizations (2 threads), each in its own child process: the runner alone (results off), then the
// runner with the results step, which streams the database condition by condition (docs/campaigns.md "Memory
// of the results step"). What may still grow is bounded: each SQLite connection's page cache (2000 KiB by
// default; the writer's and the results' connection) fills as the database outgrows it, and the results
// step holds the statistics and peaks of one condition (3334 realizations here).
void flat_memory() {
  const auto [rss100, small] = in_child([&] { return run(34, 60.0, 2, "rss100", false); });
  const auto [rss10k, large] = in_child([&] { return run(3334, 60.0, 2, "rss10000", false); });
  std::printf("peak RSS, runner: %.1f MB at %lld realizations, %.1f MB at %lld realizations (ratio %.2f, +%.1f MB)\n",
              rss100, small.realizations, rss10k, large.realizations, rss10k / rss100, rss10k - rss100);
  const auto [rss100r, small_r] = in_child([&] { return run(34, 60.0, 2, "rss100r"); });
  const auto [rss10kr, large_r] = in_child([&] { return run(3334, 60.0, 2, "rss10000r"); });
  std::printf(
      "peak RSS, runner + results: %.1f MB at %lld realizations, %.1f MB at %lld realizations (ratio %.2f, +%.1f "
      "MB)\n",
      rss100r, small_r.realizations, rss10kr, large_r.realizations, rss10kr / rss100r, rss10kr - rss100r);
  std::printf("results step on top of the runner: %.1f MB at %lld, %.1f MB at %lld realizations\n", rss100r - rss100,
              small_r.realizations, rss10kr - rss10k, large_r.realizations);
}

int sphere(int timing, double duration) {
  std::printf("campaign benchmark: WAMIT sphere heave (3 outputs), %d realizations of %g s, dt 0.05 s\n", timing,
              duration);
  machine_control();
  const auto [rss1, one] = in_child([&] { return run(timing / 3, duration, 1, "threads1"); });
  const auto [rss2, two] = in_child([&] { return run(timing / 3, duration, 2, "threads2"); });
  const double rate1 = 60.0 * double(one.realizations) / one.seconds,
               rate2 = 60.0 * double(two.realizations) / two.seconds;
  std::printf("1 thread : %8.1f realizations/min (%lld in %.2f s)\n", rate1, one.realizations, one.seconds);
  std::printf("2 threads: %8.1f realizations/min (%lld in %.2f s)\n", rate2, two.realizations, two.seconds);
  std::printf("speed-up 1 -> 2 threads: %.2fx (required >= 1.8x)\n", rate2 / rate1);
  std::printf("realizations simulated at the same time, at most: %d (1 thread), %d (2 threads)\n", one.peak_parallel,
              two.peak_parallel);
  std::printf("db size per realization: %.1f kB\n", one.db_bytes / double(one.realizations) / 1024.0);
  flat_memory();
  std::printf("peak RSS of the timing runs: %.1f MB (1 thread), %.1f MB (2 threads)\n", rss1, rss2);
  std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::create_directories(dir);
  const std::string mode = argc > 1 ? argv[1] : "merchant";
  if (mode == "sphere") return sphere(argc > 2 ? std::atoi(argv[2]) : 240, argc > 3 ? std::atof(argv[3]) : 600.0);
  if (mode == "merchant") return merchant(argc > 2 ? std::atoll(argv[2]) : 6);
  if (mode == "memory") {
    flat_memory();
    std::filesystem::remove_all(dir);
    return 0;
  }
  std::fprintf(stderr, "usage: bench_campaign [merchant [N]] | sphere [realizations [duration_s]] | memory\n");
  return 2;
}
