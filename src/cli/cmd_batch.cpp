// src/cli/cmd_batch.cpp — `certmesh batch`: many inputs, one `certmesh mesh` process each,
// N at once, one table (the paper's Sec. 6 evaluation runs whole datasets this way).
//
//   certmesh batch MANIFEST -o DIR [-j N] [--shard K/N] [--quiet] [mesh options]
//   certmesh batch --merge DIR|SUMMARY.json ... -o OUT
//
// Per input (batch_manifest.hpp) a child `certmesh mesh IN -o DIR/NAME.json --stats ...
// --quiet [mesh options]` of this same executable (batch_process.hpp), so that a batch gives
// byte for byte the meshes `certmesh mesh` gives, whatever -j; its exit code, message
// (standard error), statistics, wall time and peak memory make its row of DIR/summary.csv and
// DIR/summary.json (batch_summary.hpp). A failed input never stops the others.
// Resuming: an input whose DIR/NAME.json exists, whose provenance input_sha256 (io/mesh_json.hpp)
// equals the input's hash and whose record says it was meshed with the same options is not
// meshed again; its row is the recorded one with resumed = yes.
// Exit: 0 every input meshed; 1 some input failed (its exit code and message are in the
// table, which is complete); 2 bad usage or a bad manifest (nothing is meshed); 4 internal.
#include "args.hpp"
#include "batch_manifest.hpp"
#include "batch_merge.hpp"
#include "batch_process.hpp"
#include "batch_summary.hpp"
#include "command.hpp"
#include "guarded.hpp"
#include "mesh_options.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace certmesh::cli {
namespace {

const char* kUsage =
    "usage: certmesh batch MANIFEST -o DIR [-j N] [--threads T] [--shard K/N] [--quiet] [mesh options]\n"
    "       certmesh batch --merge DIR|SUMMARY.json ... -o OUT\n"
    "Meshes every input of MANIFEST (a text file: one path per line, relative to its folder,\n"
    "'#' comments; or a folder: its .json and .svg files) to DIR/NAME.json, one `certmesh mesh`\n"
    "process per input, N at once (-j, default 1), and writes DIR/summary.csv and\n"
    "DIR/summary.json: one row per input with its exit code, message, elements by tag,\n"
    "certified bounds, step times, bit length and peak memory. Inputs already meshed into DIR\n"
    "(same input bytes, same options) are skipped. --shard K/N meshes inputs K, K+N, ... only\n"
    "(summary-shard-K-of-N.*); --merge joins shards' summaries into OUT/summary.*.\n"
    "mesh options (as for `certmesh mesh`): --mu --rho --order --tan-phi --tan-phi-outer\n"
    "--tan-phi-linear --lambda --max-elements --max-bisections --max-bits --time-limit\n"
    "--max-edge --refine --fill-rule --split --hole X,Y --box --no-box --all-faces --repair-handles\n"
    "--check --arcs-to-cubics (--time-limit and the other limits apply to each input).\n"
    "--threads T: threads of each `mesh` process (default: the hardware's count divided by N,\n"
    "at least 1); meshes do not depend on it, and resuming ignores it.\n"
    "Exit: 0 every input meshed, 1 some input failed (see the table), 2 bad usage or manifest\n"
    "(nothing meshed), 4 internal error.\n";

std::string clock_text(long long seconds) {
  const long long h = seconds / 3600, m = seconds / 60 % 60, s = seconds % 60;
  std::string t = (h ? std::to_string(h) + ":" + (m < 10 ? "0" : "") : "") + std::to_string(m) + ":";
  return t + (s < 10 ? "0" : "") + std::to_string(s);
}

// The status line on a terminal (standard error), and the lines about failed inputs.
class Progress {
 public:
  Progress(bool quiet, std::size_t to_run)
      : tty_(!quiet && isatty(STDERR_FILENO) == 1), quiet_(quiet), to_run_(to_run), t0_(std::chrono::steady_clock::now()) {}
  void ended(bool failed) {
    ++done_;
    failed_ += failed ? 1 : 0;
  }
  void show() {
    if (!tty_) return;
    const long long elapsed_ms = milliseconds();
    std::string eta = "?";  // the mean time per input so far, times the inputs left
    if (done_ > 0)
      eta = clock_text((elapsed_ms * static_cast<long long>(to_run_ - done_) / static_cast<long long>(done_) + 999) / 1000);
    std::cerr << "\r\033[K  batch: " << done_ << "/" << to_run_ << " done, " << failed_ << " failed, elapsed "
              << clock_text(elapsed_ms / 1000) << ", ETA " << eta << std::flush;
  }
  void note(const std::string& line) {
    if (quiet_) return;
    if (tty_) std::cerr << "\r\033[K";
    std::cerr << line << '\n';
    show();
  }
  void finish() {
    if (tty_) std::cerr << "\r\033[K" << std::flush;
  }

 private:
  long long milliseconds() const {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0_).count();
  }
  bool tty_, quiet_;
  std::size_t to_run_, done_ = 0, failed_ = 0;
  std::chrono::steady_clock::time_point t0_;
};

// The input_sha256 in the provenance of a mesh JSON (its last member), read from the tail.
std::string provenance_sha256(const std::string& mesh_path) {
  std::ifstream f(mesh_path, std::ios::binary | std::ios::ate);
  if (!f) return {};
  const std::streamoff size = f.tellg();
  const std::streamoff from = size > 65536 ? size - 65536 : 0;
  f.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  f.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  const std::string key = "\"input_sha256\": \"";
  const auto at = tail.rfind(key);
  return at == std::string::npos ? std::string() : tail.substr(at + key.size(), 64);
}

// The child's standard error without the "certmesh mesh: " prefixes and the usage text; the
// notes about failure dumps (failure_dump.hpp) after the message itself.
std::string child_message(const std::string& log_path) {
  std::ifstream f(log_path);
  std::string line, msg, dumps;
  const std::string prefix = "certmesh mesh: ";
  while (std::getline(f, line)) {
    if (line.rfind("usage:", 0) == 0) break;
    if (line.rfind(prefix, 0) == 0) line = line.substr(prefix.size());
    if (line.rfind("error: ", 0) == 0) line = line.substr(7);
    std::string& to = line.rfind("failure dump", 0) == 0 ? dumps : msg;
    if (!line.empty()) to += (to.empty() ? "" : "\n") + line;
  }
  if (!dumps.empty()) msg += (msg.empty() ? "" : "\n") + dumps;
  return msg.size() > 4000 ? msg.substr(0, 4000) + " ..." : msg;
}

struct Shard {
  std::size_t k = 1, n = 1;
  std::string text() const { return std::to_string(k) + "/" + std::to_string(n); }
};

Shard parse_shard(const std::optional<std::string>& v) {
  Shard s;
  if (!v) return s;
  const auto slash = v->find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.k = std::stoul(v->substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("K");
    s.n = std::stoul(v->substr(slash + 1), &used);
    if (used != v->size() - slash - 1) throw std::invalid_argument("N");
  } catch (const std::exception&) {
    throw UsageError("--shard needs K/N (whole numbers, 1 <= K <= N), got '" + *v + "'");
  }
  if (s.k < 1 || s.k > s.n) throw UsageError("--shard needs 1 <= K <= N, got '" + *v + "'");
  return s;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& a : v) s += (s.empty() ? "" : " ") + a;
  return s;
}

int run_batch(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("expected one MANIFEST (a file or a folder)");
  const auto out = args.value("-o");
  if (!out) throw UsageError("no output folder: give -o DIR");
  const long long jobs = args.integer("-j", 1, 4096).value_or(1);
  const Shard shard = parse_shard(args.value("--shard"));
  const unsigned threads =
      parse_threads(args, std::max(1u, default_thread_count() / static_cast<unsigned>(std::min<long long>(jobs, 1024))));
  (void)parse_mesh_options(args);  // every option checked once, before any work
  std::vector<std::string> forwarded = mesh_option_arguments(args);
  for (const char* f : {"--check", "--arcs-to-cubics"})
    if (args.flag(f)) forwarded.push_back(f);
  const std::string options = join(forwarded);
  const bool quiet = args.flag("--quiet");

  const Manifest manifest = read_manifest(args.positional()[0], *out);
  prepare_output_folder(*out);
  const std::string work = batch_work_folder(*out);
  const std::string bin = own_executable();

  BatchSummary summary;
  summary.manifest = manifest.source;
  summary.options = options;
  summary.inputs = manifest.inputs.size();
  summary.shard = shard.text();
  std::vector<const BatchInput*> to_run;
  std::map<std::size_t, BatchRow> rows;  // by index
  for (const BatchInput& in : manifest.inputs) {
    if ((in.index - 1) % shard.n != shard.k - 1) continue;
    const std::string mesh = (fs::path(*out) / (in.name + ".json")).string();
    auto row = read_row_record((fs::path(work) / (in.name + ".row.json")).string(), options);
    if (row && row->exit == 0 && row->input_sha256 == in.sha256 && provenance_sha256(mesh) == in.sha256) {
      row->index = in.index;
      row->input = in.listed;
      row->resumed = true;
      rows[in.index] = *row;
    } else {
      to_run.push_back(&in);
    }
  }
  std::vector<ProcessTask> tasks;
  for (const BatchInput* in : to_run) {
    const fs::path w = fs::path(work) / in->name;
    // an earlier result of this input must not outlive a failure of this run
    std::error_code ec;
    for (const char* ext : {".json", ".failure.json", ".failure.svg"}) fs::remove(fs::path(*out) / (in->name + ext), ec);
    ProcessTask t{{bin, "mesh", in->path, "-o", (fs::path(*out) / (in->name + ".json")).string(), "--stats",
                   w.string() + ".stats.json", "--quiet"},
                  w.string() + ".log"};
    t.argv.insert(t.argv.end(), forwarded.begin(), forwarded.end());
    t.argv.push_back("--threads=" + std::to_string(threads));  // not in `options`: no mesh depends on it
    tasks.push_back(std::move(t));
  }
  Progress progress(quiet, tasks.size());
  run_processes(
      tasks, static_cast<int>(jobs),
      [&](const ProcessEnd& e) {
        const BatchInput& in = *to_run[e.task];
        const std::string stem = (fs::path(work) / in.name).string();
        BatchRow r;
        r.index = in.index;
        r.input = in.listed;
        r.name = in.name;
        r.input_sha256 = in.sha256;
        r.wall_ms = e.wall_ms;
        r.peak_rss_kib = e.peak_rss_kib;
        if (e.spawn_failed) {
          r.exit = kInternal;
          r.message = e.spawn_error;
        } else if (e.signal != 0) {
          r.exit = kInternal;
          r.message = "killed by signal " + std::to_string(e.signal) + " (" + strsignal(e.signal) + ")";
          if (const std::string m = child_message(stem + ".log"); !m.empty()) r.message += "\n" + m;
        } else {
          r.exit = e.exit_code;
          if (r.exit == kOk) {
            try {
              read_mesh_stats(r, stem + ".stats.json");
              r.output = in.name + ".json";
            } catch (const InputError& err) {
              r.exit = kInternal;
              r.message = std::string("no statistics from the mesh run: ") + err.what();
            }
          } else {
            r.message = child_message(stem + ".log");
          }
        }
        std::error_code ec;
        fs::remove(stem + ".stats.json", ec);
        if (fs::exists(stem + ".log", ec) && fs::file_size(stem + ".log", ec) == 0) fs::remove(stem + ".log", ec);
        write_row_record(stem + ".row.json", options, r);
        progress.ended(r.exit != kOk);
        if (r.exit != kOk)
          progress.note("certmesh batch: " + in.listed + ": exit " + std::to_string(r.exit) + ": " +
                        r.message.substr(0, r.message.find('\n')));
        rows[in.index] = std::move(r);
      },
      [&]() { progress.show(); });
  progress.finish();
  std::size_t failed = 0, resumed = 0;
  std::map<int, std::size_t> by_exit;
  for (auto& [index, r] : rows) {
    failed += r.exit != kOk ? 1 : 0;
    resumed += r.resumed ? 1 : 0;
    if (r.exit != kOk) ++by_exit[r.exit];
    summary.rows.push_back(r);
  }
  write_summary(*out, summary);
  if (!quiet) {
    std::cout << "certmesh batch: " << rows.size() << " inputs" << (shard.n > 1 ? " (shard " + shard.text() + ")" : "")
              << ": " << rows.size() - failed << " meshed (" << resumed << " resumed), " << failed << " failed";
    for (const auto& [code, count] : by_exit) std::cout << (code == by_exit.begin()->first ? " (" : ", ") << "exit " << code << ": " << count;
    std::cout << (by_exit.empty() ? "" : ")") << "; table " << (fs::path(*out) / (summary_stem(summary.shard) + ".csv")).string()
              << '\n';
  }
  return failed == 0 ? kOk : kCheckFailed;
}

int run(const std::vector<std::string>& argv) {
  return run_guarded("batch", kUsage, [&]() -> int {
    std::set<std::string> values = mesh_value_options(), flags = mesh_flag_options();
    values.insert({"-o", "-j", "--shard", "--threads"});
    flags.insert({"--check", "--arcs-to-cubics", "--quiet", "--help", "--merge"});
    const Args args(argv, values, flags);
    if (args.flag("--help")) {
      std::cout << kUsage;
      return kOk;
    }
    if (!args.flag("--merge")) return run_batch(args);
    const auto out = args.value("-o");
    if (!out) throw UsageError("--merge needs -o OUT (the folder of the merged summary)");
    if (args.positional().empty()) throw UsageError("--merge needs the shards' folders or summary files");
    return merge_summaries(args.positional(), *out, args.flag("--quiet"));
  });
}

const Registration reg{"batch", "mesh the inputs of a manifest, N at once, into one table", &run};

}  // namespace
}  // namespace certmesh::cli
