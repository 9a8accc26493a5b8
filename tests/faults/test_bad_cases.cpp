// The bad-input corpus tests/bad_cases/: every broken case file and command line gives exit
// code 2 and a one-line message naming the file, the key or line, and what was expected,
// and leaves no output folder behind.
//   *.yaml              first line `# expect: FRAGMENT`, optionally `# args: EXTRA ARGS`
//   command_lines.txt   `FRAGMENT | ARGUMENTS` per line ({case}, {out} substituted)
#include <gtest/gtest.h>

#include "process_support.hpp"

using namespace floe::test;

namespace {

const fs::path kCorpus = fs::path(kSource) / "tests" / "bad_cases";
const char* const kLockFile = ".floecoupler.lock";  // the coordinator's folder lock

struct Outcome {
  int code;
  std::string output;
};

Outcome run_floecoupler(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv = {kBin + "/floecoupler"};
  argv.insert(argv.end(), args.begin(), args.end());
  fs::remove(log);
  const int code = finish(spawn(argv, log));
  return {code, slurp(log)};
}

std::string header_value(const std::string& text, const std::string& tag) {
  for (const auto& line : lines_of(text))
    if (line.rfind(tag, 0) == 0) return line.substr(tag.size());
  return "";
}

void check_outcome(const Outcome& o, const std::string& what, const std::string& expect, const std::string& file,
                   const fs::path& out) {
  EXPECT_EQ(o.code, 2) << what << "\n" << o.output;
  const auto lines = lines_of(o.output);
  ASSERT_FALSE(lines.empty()) << what;
  const std::string& first = lines.front();
  EXPECT_EQ(first.rfind("floecoupler: ", 0), 0u) << what << ": " << first;
  EXPECT_NE(first.find(expect), std::string::npos) << what << ": expected \"" << expect << "\" in: " << first;
  if (!file.empty()) {
    EXPECT_NE(first.find(file), std::string::npos) << what << ": the message does not name " << file;
  }
  for (std::size_t k = 1; k < lines.size(); ++k)
    EXPECT_EQ(lines[k].rfind("floecoupler: ", 0), std::string::npos) << what << ": more than one message line:\n" << o.output;
  EXPECT_FALSE(fs::exists(out)) << what << " left " << out << " behind";
}

}  // namespace

TEST(BadCases, EveryCorpusFileIsRefusedCleanly) {
  int files = 0;
  std::vector<fs::path> corpus;
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.path().extension() == ".yaml") corpus.push_back(e.path());
  std::sort(corpus.begin(), corpus.end());
  for (const auto& path : corpus) {
    const std::string text = slurp(path);
    const std::string expect = header_value(text, "# expect: ");
    ASSERT_FALSE(expect.empty()) << path << " has no `# expect:` first line";
    const fs::path out = scratch("bad_" + path.stem().string());
    std::vector<std::string> args = {"run", path.string(), "--no-progress"};
    const std::vector<std::string> extra = words(header_value(text, "# args: "));
    const bool own_out = std::find(extra.begin(), extra.end(), "--out") != extra.end();
    if (!own_out) args.insert(args.end(), {"--out", out.string()});
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome o = run_floecoupler(args, out.string() + ".log");
    SCOPED_TRACE(path.filename().string());
    // The message names the case file, or the output folder when that is what is wrong.
    const auto out_arg = std::find(extra.begin(), extra.end(), "--out");
    const std::string named = own_out ? *(out_arg + 1) : path.filename().string();
    check_outcome(o, path.filename().string(), expect, named, own_out ? fs::path(named) : out);
    // `check` refuses the same files with the same message (output folders aside).
    if (!own_out) {
      const Outcome c = run_floecoupler({"check", path.string()}, out.string() + ".log");
      EXPECT_EQ(c.code, 2) << path.filename() << " passes `check`:\n" << c.output;
    }
    fs::remove(out.string() + ".log");
    ++files;
  }
  EXPECT_GE(files, 30);
}

TEST(BadCases, EveryBrokenCommandLineIsRefusedCleanly) {
  const std::string text = slurp(kCorpus / "command_lines.txt");
  int lines = 0;
  for (const auto& line : lines_of(text)) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar = line.find(" | ");
    ASSERT_NE(bar, std::string::npos) << line;
    const std::string expect = line.substr(0, bar);
    const fs::path out = scratch("badcl_" + std::to_string(lines));
    std::vector<std::string> args;
    for (std::string w : words(line.substr(bar + 3))) {
      for (const auto& [key, value] : {std::pair<std::string, std::string>{"{case}", kFloatingFloe}, {"{out}", out.string()},
                                       {"{bin}", kBin}})
        if (const auto at = w.find(key); at != std::string::npos) w.replace(at, key.size(), value);
      args.push_back(w);
    }
    const Outcome o = run_floecoupler(args, out.string() + ".log");
    check_outcome(o, line, expect, "", out);
    EXPECT_FALSE(fs::exists(out.string() + ".trace"));
    fs::remove(out.string() + ".log");
    ++lines;
  }
  EXPECT_GE(lines, 15);
}

// A --resume that the checkpoint does not fit (a --set that changes the particles) or that
// cannot read it is bad input: exit 2, one message naming the checkpoint and what it holds, and
// the folder exactly as it was, so that the plain --resume still continues it.
TEST(BadCases, ARefusedResumeLeavesTheFolderAsItWas) {
  const fs::path out = scratch("refused_resume");
  fs::remove_all(out);
  const std::vector<std::string> quick = {"--no-progress", "--no-plots", "--stop-after", "5"};
  std::vector<std::string> args = {"run", kFloatingFloe, "--out", out.string(), "--set", "fluid.dx=0.02"};
  args.insert(args.end(), quick.begin(), quick.end());
  Outcome o = run_floecoupler(args, out.string() + ".log");
  ASSERT_EQ(o.code, 0) << o.output;
  const std::vector<std::string> kept = {"case.yaml", "summary.json", "timeseries.csv", "timeseries.h5",
                                         "checkpoint/latest"};
  std::vector<std::string> before;
  for (const auto& f : kept) before.push_back(slurp(out / f));

  auto refused = [&](const std::vector<std::string>& extra, const std::string& expect) {
    std::vector<std::string> a = {"run", "--resume", out.string()};
    a.insert(a.end(), extra.begin(), extra.end());
    a.insert(a.end(), quick.begin(), quick.end());
    const Outcome r = run_floecoupler(a, out.string() + ".log");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("cannot resume from this checkpoint"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(expect), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(fs::absolute(out).string() + " is as it was"), std::string::npos) << r.output;
    for (std::size_t k = 0; k < kept.size(); ++k) EXPECT_EQ(slurp(out / kept[k]), before[k]) << kept[k] << " changed";
  };
  refused({"--set", "fluid.tank.length=1.2", "--set", "fluid.water.length=1.2"}, "written for another configuration");
  // A damaged coordinator checkpoint, in-process this time.
  const fs::path step = out / "checkpoint" / lines_of(slurp(out / "checkpoint" / "latest")).front();
  const std::string coordinator = slurp(step / "coordinator.bin");
  {
    std::ofstream damaged(step / "coordinator.bin", std::ios::trunc);
    damaged << "not a checkpoint";
  }
  refused({"--in-process"}, "not a floecoupler coordinator checkpoint");
  {
    std::ofstream restored(step / "coordinator.bin", std::ios::binary | std::ios::trunc);
    restored << coordinator;
  }
  std::vector<std::string> a = {"run", "--resume", out.string()};
  a.insert(a.end(), quick.begin(), quick.end());
  o = run_floecoupler(a, out.string() + ".log");
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(slurp(out / "summary.json").find("\"macro_steps\": 10"), std::string::npos) << slurp(out / "summary.json");
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

// A service program that cannot be executed ends the run at once (exit 3), not at the
// handshake's 30 s deadline, and the message says what was looked for.
TEST(BadCases, AServiceCommandThatIsNoProgramIsBadInput) {
  // Checked before anything starts: exit 2, one line naming the key and where it looked, no folder.
  const fs::path out = scratch("no_service");
  fs::remove_all(out);
  const Outcome o = run_floecoupler({"run", kFloatingFloe, "--out", out.string(), "--no-progress", "--no-plots",
                                     "--set", "run.services.fluid.command=[/nonexistent/fluid_service]"},
                                    out.string() + ".log");
  check_outcome(o, "a command that does not exist", "run.services.fluid.command: '/nonexistent/fluid_service' is not an executable file",
                kFloatingFloe, out);
  // A relative path is taken from the case file's folder, wherever the run is started.
  const fs::path cases = scratch("case_folder");
  fs::create_directories(cases / "bin");
  fs::copy_file(kFloatingFloe, cases / "floe.yaml");
  fs::create_symlink(kBin + "/fluid_service", cases / "bin" / "fluid_service");
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  const Outcome ok = run_floecoupler({"run", (cases / "floe.yaml").string(), "--out", out.string(), "--no-progress",
                                      "--no-plots", "--set", "fluid.dx=0.02", "--set", "run.t_end=0.01", "--set",
                                      "run.services.fluid.command=[bin/fluid_service]"},
                                     out.string() + ".log");
  fs::current_path(cwd);
  EXPECT_EQ(ok.code, 0) << ok.output;
  fs::remove_all(out);
  fs::remove_all(cases);
  fs::remove(out.string() + ".log");
}

// A launcher command that starts the service in the background and exits 0 is not a failure:
// the handshake waits for the service it started.
TEST(BadCases, ALauncherThatExitsAfterStartingItsServiceStillRuns) {
  const fs::path out = scratch("background_launcher");
  fs::remove_all(out);
  const std::string command = "run.services.fluid.command=[sh, -c, '" + kBin + "/fluid_service \"$@\" &', sh]";
  const Outcome o = run_floecoupler({"run", kFloatingFloe, "--out", out.string(), "--no-progress", "--no-plots",
                                     "--set", "fluid.dx=0.02", "--stop-after", "3", "--set", command},
                                    out.string() + ".log");
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(slurp(out / "summary.json").find("\"macro_steps\": 3"), std::string::npos) << o.output;
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

// run.services.ROLE.command takes a bare program name: the programs beside floecoupler are found
// first (the test's own PATH does not hold the build's bin/).
TEST(BadCases, ABareServiceNameFindsTheBuildsProgram) {
  const fs::path out = scratch("bare_service_name");
  fs::remove_all(out);
  const Outcome o = run_floecoupler({"run", kFloatingFloe, "--out", out.string(), "--no-progress", "--no-plots",
                                     "--set", "fluid.dx=0.02", "--stop-after", "3", "--set",
                                     "run.services.ice.command=[env, OMP_NUM_THREADS=1, ice_service, --model, elastic]"},
                                    out.string() + ".log");
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(slurp(out / "summary.json").find("floe_ice/elastic"), std::string::npos) << slurp(out / "summary.json");
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

// Ctrl-C or SIGTERM while the coordinator waits for a service started by hand ends it at once.
TEST(BadCases, SigtermWhileWaitingForAServiceEndsTheRunAtOnce) {
  const fs::path out = scratch("waiting_for_service");
  fs::remove_all(out);
  const pid_t pid = spawn({kBin + "/floecoupler", "run", kFloatingFloe, "--out", out.string(), "--no-progress",
                           "--set", "run.endpoint=ipc://" + out.string() + ".sock", "--set",
                           "run.services.ice.endpoint=ipc://" + out.string() + ".sock"},
                          out.string() + ".log");
  ASSERT_TRUE(wait_until([&] { return slurp(out.string() + ".log").find("waiting for the ice service") != std::string::npos; },
                         std::chrono::milliseconds(10000)))
      << slurp(out.string() + ".log");
  const auto t0 = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  const auto code = wait_exit(pid, std::chrono::milliseconds(5000));
  ASSERT_TRUE(code.has_value()) << "still waiting 5 s after SIGTERM";
  EXPECT_EQ(*code, 128 + SIGTERM);
  EXPECT_LT(ms_since(t0), 2000.0);
  EXPECT_NE(slurp(out.string() + ".log").find("interrupted by SIGTERM while waiting for the services to connect"),
            std::string::npos)
      << slurp(out.string() + ".log");
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

// A case too large for the machine is refused before anything is allocated: under `ulimit -v`
// (400 MB of address space) the floating floe at dx = 0.5 mm (8e5 fluid particles, about 0.8 GB)
// exits 2 with the one-line message, naming dx, the particles, the memory and the limit, where it
// would otherwise die allocating; the same case at its own dx passes `check` under that limit.
TEST(BadCases, ACaseTooLargeForTheMachineIsRefusedBeforeItAllocates) {
  const fs::path out = scratch("too_large");
  const std::string limited = "ulimit -v 400000 && exec " + kBin + "/floecoupler ";
  fs::remove(out.string() + ".log");
  const int code = finish(spawn({"/bin/bash", "-c", limited + "run " + kFloatingFloe + " --out " + out.string() +
                                                        " --set fluid.dx=0.0005"},
                                out.string() + ".log"));
  const Outcome o{code, slurp(out.string() + ".log")};
  check_outcome(o, "run under ulimit -v", "fluid.dx: dx = 0.0005 m makes about 8.", kFloatingFloe, out);
  for (const char* part : {"particles (fluid 8e+05", "which need about", "(ulimit -v)", "expected a coarser dx"})
    EXPECT_NE(o.output.find(part), std::string::npos) << part << " missing: " << o.output;
  fs::remove(out.string() + ".log");
  const int ok = finish(spawn({"/bin/bash", "-c", limited + "check " + kFloatingFloe}, out.string() + ".log"));
  EXPECT_EQ(ok, 0) << slurp(out.string() + ".log");
  fs::remove(out.string() + ".log");
}

// One run per folder: a second run into the folder of an earlier one is refused (exit 2, the
// folder as it was) unless --overwrite, which clears it entirely; a folder with other files is
// never cleared; without --out a repeated run goes to the next free out/<name>.N.
TEST(BadCases, ASecondRunIntoAFolderIsRefusedUnlessOverwrite) {
  const std::string tiny = " --set fluid.dx=0.02 --set run.t_end=0.01 --no-progress --no-plots --in-process";
  const fs::path out = scratch("folder");
  auto run = [&](const std::string& extra) {
    std::vector<std::string> args = {"run", kFloatingFloe};
    for (const auto& w : words(extra + tiny)) args.push_back(w);
    return run_floecoupler(args, out.string() + ".log");
  };
  ASSERT_EQ(run("--out " + out.string()).code, 0);
  const std::string summary = slurp(out / "summary.json");
  fs::create_directories(out / "plots");
  std::ofstream(out / "plots" / "old_plot.png") << "an earlier run's plot";
  const Outcome again = run("--out " + out.string());
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find(out.string() + ": holds an earlier run"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(slurp(out / "summary.json"), summary) << "the refused run touched the earlier one";
  EXPECT_TRUE(fs::exists(out / "plots" / "old_plot.png"));
  ASSERT_EQ(run("--overwrite --out " + out.string()).code, 0);
  EXPECT_FALSE(fs::exists(out / "plots" / "old_plot.png")) << "--overwrite left the earlier run's plot";
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  // A folder of other files: refused even with --overwrite, and kept.
  const fs::path other = scratch("not_a_run");
  fs::create_directories(other);
  std::ofstream(other / "notes.txt") << "mine";
  const Outcome refused = run("--overwrite --out " + other.string());
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("is not empty and holds no floecoupler run"), std::string::npos) << refused.output;
  EXPECT_EQ(slurp(other / "notes.txt"), "mine");
  // No --out: out/<run.name>, then out/<run.name>.2.
  const fs::path cwd = fs::current_path(), home = scratch("default_out");
  fs::create_directories(home);
  fs::current_path(home);
  EXPECT_EQ(run("").code, 0);
  const Outcome second = run("");
  fs::current_path(cwd);
  EXPECT_EQ(second.code, 0) << second.output;
  EXPECT_TRUE(fs::exists(home / "out" / "floating_floe" / "summary.json"));
  EXPECT_TRUE(fs::exists(home / "out" / "floating_floe.2" / "summary.json")) << second.output;
  for (const auto& p : {out, other, home}) fs::remove_all(p);
  fs::remove(out.string() + ".log");
}

// One run at a time per folder: while a run writes into a folder, a resume of it and an
// --overwrite into it are refused (exit 2, one line naming the running pid) and leave the running
// one alone; once it has ended the folder is free again. Before, two resumes of one folder ran
// side by side and appended to the same time series.
TEST(BadCases, AFolderARunIsWritingIsRefusedToASecondRun) {
  const fs::path out = scratch("busy_folder");
  fs::remove_all(out);
  const std::string log = out.string() + ".log";
  const pid_t first = spawn({kBin + "/floecoupler", "run", kFloatingFloe, "--out", out.string(), "--no-progress",
                             "--no-plots", "--in-process", "--set", "run.t_end=1000"},
                            log);
  ASSERT_TRUE(wait_until([&] { return fs::exists(out / "timeseries.csv"); }, std::chrono::milliseconds(20000))) << slurp(log);
  const std::string pid = std::to_string(first);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", "--resume", out.string(), "--no-progress"},
        std::vector<std::string>{"run", kFloatingFloe, "--overwrite", "--out", out.string(), "--no-progress"}}) {
    const Outcome o = run_floecoupler(args, out.string() + ".second.log");
    EXPECT_EQ(o.code, 2) << o.output;
    EXPECT_NE(o.output.find(out.string() + ": another floecoupler run (pid " + pid + ") is writing to this folder"),
              std::string::npos)
        << o.output;
    EXPECT_EQ(lines_of(o.output).size(), 1u) << o.output;
    EXPECT_TRUE(fs::exists(out / "case.yaml")) << "the refused run cleared the running one's folder";
  }
  EXPECT_FALSE(wait_exit(first, std::chrono::milliseconds(0)).has_value()) << "the running run stopped: " << slurp(log);
  kill(first, SIGINT);
  ASSERT_TRUE(wait_exit(first, std::chrono::milliseconds(20000)).has_value()) << slurp(log);
  EXPECT_FALSE(fs::exists(out / kLockFile)) << "the ended run left its lock file";
  const Outcome after = run_floecoupler({"run", kFloatingFloe, "--overwrite", "--out", out.string(), "--no-progress",
                                         "--no-plots", "--in-process", "--set", "run.t_end=0.01"},
                                        out.string() + ".second.log");
  EXPECT_EQ(after.code, 0) << after.output;
  fs::remove_all(out);
  fs::remove(log);
  fs::remove(out.string() + ".second.log");
}

// A mistyped FLOE_THREADS is bad input for the coordinator and for a hand-started service: exit 2
// with one line naming the value and the two settings, no folder made (before, anything but
// "adaptive" silently meant OpenMP's own count).
TEST(BadCases, AMistypedThreadSettingIsBadInput) {
  const fs::path out = scratch("bad_threads");
  fs::remove_all(out);
  setenv("FLOE_THREADS", "adaptiv", 1);
  const Outcome run = run_floecoupler({"run", kFloatingFloe, "--out", out.string(), "--no-progress"}, out.string() + ".log");
  fs::remove(out.string() + ".service.log");
  const int service = finish(spawn({kBin + "/ice_service", "--connect", "ipc://" + out.string() + ".sock"},
                                   out.string() + ".service.log"));
  const std::string service_output = slurp(out.string() + ".service.log");
  unsetenv("FLOE_THREADS");
  check_outcome(run, "FLOE_THREADS=adaptiv", "FLOE_THREADS=adaptiv is not a thread setting: expected adaptive (the default) or fixed", "", out);
  EXPECT_EQ(service, 2) << service_output;
  EXPECT_EQ(service_output, "ice_service: FLOE_THREADS=adaptiv is not a thread setting: expected adaptive (the default) or fixed\n");
  fs::remove(out.string() + ".log");
  fs::remove(out.string() + ".service.log");
}
