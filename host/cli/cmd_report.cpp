// `fcomb report`: the speed-against-error report. Reuses analyze, conform and bench results when given, runs the
// missing ones (as this executable's own subcommands, so the numbers are exactly what those commands print), then
// makes the page, the joined JSON and the plots with tools/report.py, all in a scratch folder, and commits the
// whole set into --out at once (io::StagedOutputs).
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench/kernels.hpp"

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/output_files.hpp"
#include "cli/vulkan_session.hpp"
#include "models/domain.hpp"

namespace fcomb::cli {
namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  std::string out = "report";
  std::string analyze_dir, conform_json, bench_json;  // reuse these instead of running
  std::string device;
  std::string python = FCOMB_SOURCE_DIR "/.venv/bin/python";
  bool quick = false;
};

// Runs argv (no shell) and returns its exit status; stdout goes to `log`.
int run_child(const std::vector<std::string>& args, const fs::path& log) {
  std::fprintf(stderr, "fcomb report: running %s\n", args.size() > 1 ? args[1].c_str() : args[0].c_str());
  std::fflush(nullptr);
  // SIGINT / SIGTERM are held until the child is registered, so the clean-up always ends it before it removes
  // the scratch folder the child writes into.
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  sigprocmask(SIG_BLOCK, &block, &old);
  const pid_t pid = fork();
  if (pid < 0) {
    sigprocmask(SIG_SETMASK, &old, nullptr);
    throw io::OutputError("fork failed");
  }
  if (pid == 0) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    sigprocmask(SIG_SETMASK, &old, nullptr);
    std::FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (!f) _exit(kExitBadInput);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  io::register_child(pid);
  sigprocmask(SIG_SETMASK, &old, nullptr);
  int status = 0;
  pid_t waited;
  while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  io::unregister_child(pid);
  if (waited < 0) throw io::OutputError("waitpid failed");
  return WIFEXITED(status) ? WEXITSTATUS(status) : kExitCheckFailed;
}

void copy_into(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  fs::copy(from, to, fs::copy_options::overwrite_existing | fs::copy_options::recursive, ec);
  if (ec) throw io::OutputError(fmt::format("cannot copy {} to {}: {}", from.string(), to.string(), ec.message()));
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw io::OutputError("cannot read back " + p.string());
  return bytes;
}

bool conformance_passed(const fs::path& conform_json) {
  std::ifstream in(conform_json);
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.at("passed").get<bool>() && j.value("validation_messages", 0) == 0;
  } catch (const nlohmann::json::exception& e) {
    throw DomainError(fmt::format("{}: not a `fcomb conform --json` file ({})", conform_json.string(), e.what()));
  }
}

int run(const ReportOptions& o) {
  const fs::path out = o.out;
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  for (const auto& [given, what] :
       {std::pair{o.analyze_dir, "--analyze"}, {o.conform_json, "--conform"}, {o.bench_json, "--bench"}}) {
    if (!given.empty() && !fs::exists(given))
      throw DomainError(fmt::format("{} {}: no such file or folder", what, given));
  }
  const std::string script = FCOMB_SOURCE_DIR "/tools/report.py";
  if (!fs::exists(o.python) || !fs::exists(script)) {
    throw DomainError(fmt::format("the report needs {} and {} (run tools/setup.sh)", o.python, script));
  }
  if (!o.device.empty() && (o.conform_json.empty() || o.bench_json.empty())) {
    // Resolve --device here, before any output or child run: otherwise each child would print its own error line
    // after the report's progress lines. The session is closed again at once; the children open their own.
    open_session(o.device, false);
  }
  // Every file of the report (the page, the joined JSON, the plots, the data it was made from and the logs)
  // appears in --out together or not at all: the work happens in a scratch folder and io::StagedOutputs commits the
  // whole set at the end. The page and the joined JSON are staged now, so an unwritable --out fails before the
  // runs.
  io::StagedOutputs outputs;
  outputs.stage(out / "README.md");
  outputs.stage(out / "report.json");
  // The run's own scratch folder: the children and tools/report.py write there; nothing of it is a result until
  // io::StagedOutputs commits its files into --out. Removed when the run ends, however it ends (a signal too).
  const io::ScratchFolder work("fcomb-report");
  const fs::path data = work.path() / "data";
  std::error_code ec;
  fs::create_directories(data, ec);
  if (ec) throw io::OutputError(fmt::format("cannot create {}: {}", data.string(), ec.message()));
  std::vector<std::string> device;
  if (!o.device.empty()) device = {"--device", o.device};
  // Given inputs already where the report keeps them (`--analyze report/data/analyze --out report`) stay as they
  // are; any other given input is protected, so no output of the report can replace it.
  std::vector<fs::path> in_place;
  auto reuse = [&](const fs::path& given, const fs::path& rel) {
    std::error_code same_ec;
    if (fs::exists(out / rel, same_ec) && fs::equivalent(given, out / rel, same_ec)) {
      in_place.push_back(rel);
    } else if (fs::is_directory(given)) {
      for (const auto& e : fs::recursive_directory_iterator(given)) {
        if (e.is_regular_file()) outputs.protect_input(e.path());
      }
    } else {
      outputs.protect_input(given);
    }
    copy_into(given, data / rel.filename());
  };

  if (!o.analyze_dir.empty()) {
    reuse(o.analyze_dir, fs::path("data") / "analyze");
  } else if (run_child({self, "analyze", "--quiet", "--out", (data / "analyze").string()}, data / "analyze.log") != 0) {
    throw io::OutputError("fcomb analyze failed (its error is above); nothing written");
  }
  if (!o.conform_json.empty()) {
    reuse(o.conform_json, fs::path("data") / "conform.json");
  } else {
    std::vector<std::string> args{self, "conform", "--json", (data / "conform.json").string()};
    args.insert(args.end(), device.begin(), device.end());
    // A failing conformance still gives a report (marked FAIL per model); only a run that wrote nothing stops it.
    run_child(args, data / "conform.log");
    if (!fs::exists(data / "conform.json"))
      throw io::OutputError("fcomb conform wrote no results (its error is above); nothing written");
  }
  if (!o.bench_json.empty()) {
    reuse(o.bench_json, fs::path("data") / "bench.json");
  } else {
    std::vector<std::string> args{self, "bench", "--json", (data / "bench.json").string()};
    if (o.quick) args.push_back("--quick");
    args.insert(args.end(), device.begin(), device.end());
    if (run_child(args, data / "bench.log") != 0)
      throw io::OutputError("fcomb bench failed (its error is above); nothing written");
  }
  // The report's labels and groupings are the catalogue's: the script reads them instead of keeping a copy.
  nlohmann::json catalogue = nlohmann::json::array();
  for (const bench::Kernel& k : bench::all_kernels(true)) {
    catalogue.push_back({{"name", k.name},
                         {"label", k.label},
                         {"same_function_as", k.same_function_as},
                         {"physically_based", k.brdf},
                         {"block_in_shader", k.block_in_shader}});
  }
  io::write_bytes_checked(data / "catalogue.json", catalogue.dump(1) + "\n");
  const int rc = run_child({o.python, script, work.path().string()}, data / "report.log");
  // Nothing is committed on a failure: --out keeps what it had. The script's one-line reason is on stderr above.
  if (rc != 0) throw io::OutputError(fmt::format("tools/report.py failed with {}; nothing written", rc));
  const bool passed = conformance_passed(data / "conform.json");
  for (const auto& e : fs::recursive_directory_iterator(work.path())) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), work.path());
    bool kept = false;
    for (const fs::path& p : in_place) {
      const auto mismatch = std::mismatch(p.begin(), p.end(), rel.begin(), rel.end());
      kept = kept || mismatch.first == p.end();
    }
    if (kept) continue;
    std::string bytes = read_all(e.path());
    if (rel.extension() == ".log") {
      // The logs name the scratch folder the tools wrote to; what they wrote lands in --out.
      const std::string from = work.path().string(), to = out.string();
      for (std::size_t at = bytes.find(from); at != std::string::npos; at = bytes.find(from, at + to.size()))
        bytes.replace(at, from.size(), to);
    }
    outputs.write(out / rel, bytes);
  }
  outputs.commit();
  std::printf("report: %s/README.md\n", out.string().c_str());
  // The page is written either way (it marks the failing models), but a report of a failed conformance is a
  // failed check, not a success.
  if (!passed) {
    std::fprintf(stderr, "fcomb report: the conformance it summarises failed (see %s)\n",
                 (out / "data" / "conform.json").string().c_str());
    return kExitCheckFailed;
  }
  return kExitOk;
}

}  // namespace

Command add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* sub = app.add_subcommand("report", "write the speed-against-error report (page, tables, Pareto plots)");
  sub->add_option("--out", o->out, "report folder (default report)");
  sub->add_option("--analyze", o->analyze_dir, "reuse this `fcomb analyze` output folder");
  sub->add_option("--conform", o->conform_json, "reuse this `fcomb conform --json` file");
  sub->add_option("--bench", o->bench_json, "reuse this `fcomb bench --json` file");
  sub->add_option("--device", o->device, "device for the runs it makes");
  sub->add_option("--python", o->python, "Python with numpy and matplotlib (default the set-up's .venv)");
  sub->add_flag("--quick", o->quick, "a quick benchmark (smoke runs)");
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
