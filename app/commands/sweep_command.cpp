// `flumelab sweep FILE --out DIR`: the grid of a sweep file, each case a run directory under
// DIR/cases/, several at once (child processes) or over MPI ranks, resumable, one results.csv.
#include "app/case/case_runner.hpp"
#include "app/case/design_model.hpp"
#include "app/case/parameters.hpp"
#include "app/case/preset_file.hpp"
#include "app/case/progress_line.hpp"
#include "app/case/run_directory.hpp"
#include "app/case/sweep_plan.hpp"
#include "app/case/sweep_results.hpp"
#include "app/case/thread_count_file.hpp"
#include "app/commands/commands.hpp"
#include "app/commands/sweep_ranks.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

namespace flumelab {
namespace {

namespace fs = std::filesystem;

volatile sig_atomic_t interrupted = 0;
void on_signal(int) { interrupted = 1; }

std::string case_directory(const std::string& out, const SweepCase& c) { return out + "/cases/" + c.name; }

// The preset a case's directory ran, written as this sweep's is: compared as configs, with the
// checkpoint interval (it changes when the state is saved, never the result) taken from the sweep's.
std::string ran_preset_text(const std::string& directory, const SweepCase& c) {
  CaseConfig ran = parse_preset(read_run_file(directory, "preset.toml"), directory + "/preset.toml");
  ran.time.checkpoint_interval_s = c.config.time.checkpoint_interval_s;
  return write_preset(ran);
}

// What the case's run directory holds: "finished" (with the same preset), "resumable" (killed or
// interrupted after a checkpoint: it continues from there), "absent" (nothing yet, or a run that
// failed or stopped before its first checkpoint: it is run again), or "foreign" (a finished or
// started run of another preset: the user's data, not ours to replace).
std::string case_state(const std::string& out, const SweepCase& c) {
  const std::string directory = case_directory(out, c);
  if (!fs::exists(directory + "/preset.toml")) return "absent";
  // Compared as configs, so a run written before a key was added to the table still counts where
  // that key's default is what it ran (preset_difference names the key where it is not).
  try {
    if (ran_preset_text(directory, c) != write_preset(c.config)) return "foreign";
  } catch (const PresetError&) {
    return "foreign";
  }
  if (run_finished(directory)) return "finished";
  const std::string status = read_run_file(directory, "status.json");
  const bool stopped = status.find("\"running\"") != std::string::npos || status.find("\"interrupted\"") != std::string::npos;
  return stopped && fs::is_regular_file(directory + "/checkpoint.h5") ? "resumable" : "absent";
}

// The identity of a sweep directory: the sweep file, its base and the case list.
std::string plan_text(const SweepPlan& plan) {
  std::ostringstream out;
  out << "# flumelab sweep: the cases of this directory (written by `flumelab sweep`)\n"
      << "sweep_file = \"" << plan.file << "\"\nbase = \"" << plan.base_preset << "\"\n";
  for (const SweepCase& c : plan.cases) {
    out << "[[case]]\nname = \"" << c.name << "\"\noverrides = [";
    for (std::size_t k = 0; k < c.overrides.size(); ++k) out << (k ? ", " : "") << "\"" << c.overrides[k] << "\"";
    out << "]\n";
  }
  return out.str();
}

// The first key whose value differs between the preset a case's directory ran and this sweep's
// (as `section.key: X there, Y in this sweep`), so that a user sees what is in the way. A run
// written before a key existed reads that key's default.
std::string preset_difference(const std::string& out, const SweepCase& c) {
  const std::string directory = case_directory(out, c);
  std::string ran_text;
  try {
    ran_text = ran_preset_text(directory, c);
  } catch (const std::exception& e) {
    return std::string("its preset.toml does not load: ") + e.what();
  }
  std::istringstream there(ran_text), here(write_preset(c.config));
  std::string a, b, section;
  auto value = [](const std::string& line) {
    const std::size_t equals = line.find('='), comment = line.find("  #");
    std::string v = line.substr(equals + 1, comment == std::string::npos ? std::string::npos : comment - equals - 1);
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.erase(v.begin());
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.pop_back();
    return v;
  };
  while (std::getline(there, a) && std::getline(here, b)) {
    if (!a.empty() && a.front() == '[') section = a.substr(a.find_first_not_of('['), a.find(']') - a.find_first_not_of('['));
    if (a == b) continue;
    const std::size_t equals = a.find('=');
    if (equals == std::string::npos || equals != b.find('=') || a.compare(0, equals, b, 0, equals) != 0)
      return "the presets differ at '" + a + "' there against '" + b + "' in this sweep";
    std::string key = a.substr(0, equals);
    while (!key.empty() && key.back() == ' ') key.pop_back();
    return "key '" + section + "." + key + "' is " + value(a) + " there, " + value(b) + " in this sweep";
  }
  return "the presets differ in length";
}

// Prepares DIR: new or empty, or a sweep directory whose cases (those already there) ran the same
// presets. Throws PresetError (exit 2) otherwise, naming what is in the way.
void prepare_directory(const std::string& out, const SweepPlan& plan, const std::vector<const SweepCase*>& cases) {
  std::error_code error;
  if (fs::exists(out) && !fs::is_directory(out)) throw PresetError("--out " + out + " is a file, not a directory");
  if (fs::exists(out) && !fs::is_empty(out, error)) {
    if (!fs::exists(out + "/sweep-cases.toml"))
      throw PresetError("--out " + out + " holds files that are not a flumelab sweep; choose a new or empty directory");
    for (const SweepCase* c : cases)
      if (case_state(out, *c) == "foreign")
        throw PresetError("--out " + out + ": " + c->name + " there ran a different preset than this sweep's " +
                          c->name + " (" + preset_difference(out, *c) +
                          "; another sweep file, --dp, --duration or --set); choose a new --out, or the --set that "
                          "gives the case's value");
  }
  fs::create_directories(out + "/cases", error);
  if (error) throw PresetError("--out " + out + ": cannot create the directory (" + error.message() + ")");
  std::ofstream file(out + "/sweep-cases.toml");
  file << plan_text(plan);
  file.flush();
  if (!file) throw std::runtime_error(out + "/sweep-cases.toml: cannot be written (a full disk?)");
}

// --reuse-from: each case not yet in DIR that finished in another sweep's directory with the same
// preset is taken over (its files hard-linked, copied where links cannot be made) instead of run.
// check_reuse_sources throws PresetError (exit 2) for a directory that is not a sweep's or is DIR itself.
void check_reuse_sources(const std::string& out, const std::vector<std::string>& sources) {
  for (const std::string& source : sources) {
    std::error_code error;
    if (!fs::is_directory(source) || !fs::exists(source + "/sweep-cases.toml"))
      throw PresetError("--reuse-from " + source + ": not a flumelab sweep directory (no sweep-cases.toml)");
    if (fs::equivalent(source, out, error))
      throw PresetError("--reuse-from " + source + ": is the --out directory itself");
  }
}

void take_over_finished_cases(const std::string& out, const std::vector<std::string>& sources,
                              const std::vector<const SweepCase*>& cases, bool quiet) {
  std::vector<std::string> candidates;
  for (const std::string& source : sources) {
    std::error_code error;
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(source + "/cases", error))
      if (entry.is_directory() && run_finished(entry.path().string())) found.push_back(entry.path().string());
    std::sort(found.begin(), found.end());
    candidates.insert(candidates.end(), found.begin(), found.end());
  }
  for (const SweepCase* c : cases) {
    const std::string target = case_directory(out, *c);
    if (!c->invalid.empty() || fs::exists(target)) continue;
    const std::string wanted = write_preset(c->config);
    for (const std::string& candidate : candidates) {
      try {
        if (ran_preset_text(candidate, *c) != wanted) continue;
      } catch (const std::exception&) {
        continue;
      }
      std::error_code error;
      fs::copy(candidate, target, fs::copy_options::recursive | fs::copy_options::create_hard_links, error);
      if (error) {
        fs::remove_all(target);
        fs::copy(candidate, target, fs::copy_options::recursive);
      }
      std::ofstream(out + "/cases/" + c->name + ".toml") << wanted;
      std::ofstream(out + "/cases/" + c->name + ".log") << "taken over from " << candidate
                                                        << " (finished there with the same preset)\n";
      if (!quiet) std::fprintf(stderr, "  %s: finished in %s with the same preset, taken over\n", c->name.c_str(),
                               candidate.c_str());
      break;
    }
  }
}

// DIR/results.csv from the rows' CSV lines in case order, written aside and renamed over the old one.
void write_results(const std::string& out, const std::map<int, std::string>& lines) {
  const std::string path = out + "/results.csv", temporary = path + ".part";
  {
    std::ofstream file(temporary);
    file << sweep_header() << "\n";
    for (const auto& [index, line] : lines) file << line << "\n";
    file.flush();
    if (!file) throw std::runtime_error(temporary + ": cannot be written (disk full?)");
  }
  fs::rename(temporary, path);
}

void write_results(const std::string& out, const std::map<int, SweepRow>& rows) {
  std::map<int, std::string> lines;
  for (const auto& [index, row] : rows) lines[index] = format_sweep_row(row);
  write_results(out, lines);
}

SweepRow measured_row(const SweepCase& c, const std::string& out, const std::string& status) {
  try {
    return sweep_row(c.name, c.config, case_directory(out, c), status);
  } catch (const std::exception& e) {
    SweepRow row = sweep_row(c.name, c.config, case_directory(out, c), "not-measured");
    row.status = std::string("analysis failed: ") + e.what();
    return row;
  }
}

std::string run_status(const std::string& directory) {
  const std::string text = read_run_file(directory, "status.json");
  const auto field = [&](const std::string& key) {
    const std::size_t at = text.find("\"" + key + "\": \"");
    if (at == std::string::npos) return std::string();
    const std::size_t begin = at + key.size() + 5, end = text.find('"', begin);
    return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  };
  const std::string status = field("status");
  if (status == "finished") return status;
  const std::string message = field("message");
  return "failed" + (message.empty() ? std::string() : ": " + message);
}

// Simulated seconds a running case has reached (the last line of its energy.csv, flushed per output).
double simulated_so_far(const std::string& directory) {
  std::ifstream in(directory + "/energy.csv");
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  try {
    return last.empty() || !std::isdigit(static_cast<unsigned char>(last[0])) ? 0.0 : std::stod(last);
  } catch (const std::exception&) {
    return 0.0;
  }
}

std::string clock_text(double seconds) {
  const long s = static_cast<long>(std::max(0.0, seconds) + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

struct Child {
  pid_t pid = 0;
  const SweepCase* sweep_case = nullptr;
  int threads = 1;
};

// The file a running case reads its thread count from (`flumelab run --threads-file`).
std::string threads_file(const std::string& out, const SweepCase& c) { return out + "/cases/" + c.name + ".threads"; }

// Starts `flumelab run` for a case in a child process whose output goes to DIR/cases/NAME.log; the
// child dies with the sweep (PR_SET_PDEATHSIG), so a killed sweep leaves no orphans running.
pid_t start_case(const std::string& out, const SweepCase& c, int threads, bool vtu) {
  const std::string preset = out + "/cases/" + c.name + ".toml", log = out + "/cases/" + c.name + ".log";
  {
    std::ofstream file(preset);
    file << write_preset(c.config);
    if (!file) throw std::runtime_error(preset + ": cannot be written");
  }
  if (!ThreadCountFile::write(threads_file(out, c), threads))
    throw std::runtime_error(threads_file(out, c) + ": cannot be written");
  std::vector<std::string> arguments = {"flumelab", "run", preset, "--out", case_directory(out, c), "--quiet",
                                        "--threads", std::to_string(threads), "--threads-file", threads_file(out, c)};
  const bool resuming = case_state(out, c) == "resumable";
  if (resuming)  // killed or interrupted after a checkpoint: continue it
    arguments = {"flumelab", "run", "--resume", case_directory(out, c), "--quiet", "--threads", std::to_string(threads),
                 "--threads-file", threads_file(out, c)};
  else if (fs::exists(case_directory(out, c)))
    arguments.push_back("--overwrite");  // a run that did not finish
  if (!vtu) arguments.push_back("--no-vtu");
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a case: ") + std::strerror(errno));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | (resuming ? O_APPEND : O_TRUNC), 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> argv;
    for (std::string& a : arguments) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    std::fprintf(stderr, "flumelab sweep: cannot start /proc/self/exe: %s\n", std::strerror(errno));
    _exit(127);
  }
  return pid;
}

void print_row(const SweepRow& row) {
  std::fprintf(stderr, "  %s %s: K_r %.3f (model %.3f), H_I %.4f m, p_swl %.0f / %.0f Pa, %.0f s\n",
               row.case_name.c_str(), row.status.c_str(), row.Kr_2gauge, row.Kr_model, row.H_incident, row.p_swl_max,
               row.p_swl_min, row.wall_s);
}

// With no case left to start, the running cases share the whole budget of `jobs x threads`: each
// reads its new count at its next output (results do not depend on the thread count).
void widen(const std::string& out, int budget, std::vector<Child>& running, bool quiet) {
  if (running.empty()) return;
  const int share = budget / static_cast<int>(running.size()), extra = budget % static_cast<int>(running.size());
  for (std::size_t k = 0; k < running.size(); ++k) {
    const int threads = share + (static_cast<int>(k) < extra ? 1 : 0);
    if (threads <= running[k].threads || !ThreadCountFile::write(threads_file(out, *running[k].sweep_case), threads))
      continue;
    if (!quiet)
      std::fprintf(stderr, "  %s: no case left to start, it takes %d threads\n", running[k].sweep_case->name.c_str(),
                   threads);
    running[k].threads = threads;
  }
}

// One process: up to `jobs` cases at a time as child processes.
int run_locally(const SweepOptions& options, const SweepPlan& plan, const std::vector<const SweepCase*>& cases) {
  // Ctrl-C or SIGTERM: stop the cases between outputs (they are run again on resume), write the table.
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, options.jobs);
  const int threads = options.threads > 0 ? options.threads : std::max(1, cores / jobs);
  std::map<int, SweepRow> rows;
  std::vector<const SweepCase*> pending;
  // resumed_seconds: what resumed cases had simulated before this command, not counted as its progress.
  double total_seconds = 0.0, done_seconds = 0.0, resumed_seconds = 0.0;
  int skipped = 0, failed = 0;
  for (const SweepCase* c : cases) {
    if (!c->invalid.empty()) {
      rows[c->index] = sweep_row(c->name, c->config, "", "invalid: " + c->invalid);
      ++failed;
    } else if (case_state(options.out, *c) == "finished") {
      rows[c->index] = measured_row(*c, options.out, "finished");
      ++skipped;
    } else {
      pending.push_back(c);
      total_seconds += c->config.time.duration_s;
    }
  }
  write_results(options.out, rows);
  if (!options.quiet)
    std::fprintf(stderr, "flumelab sweep %s: %zu cases (%d finished before, %zu to run, %zu invalid), %d at a time with "
                 "%d threads each; cases in %s/cases\n",
                 plan.name.c_str(), cases.size(), skipped, pending.size(), plan.invalid.size(), jobs, threads,
                 options.out.c_str());
  std::vector<Child> running;
  std::size_t next = 0;
  const auto start = std::chrono::steady_clock::now();
  ProgressLine progress_line(stderr, 2.0, 60.0);
  while (next < pending.size() || !running.empty()) {
    while (!interrupted && next < pending.size() && static_cast<int>(running.size()) < jobs) {
      if (case_state(options.out, *pending[next]) == "resumable")
        resumed_seconds += simulated_so_far(case_directory(options.out, *pending[next]));
      running.push_back({start_case(options.out, *pending[next], threads, options.vtu), pending[next], threads});
      ++next;
    }
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, WNOHANG);
    if (pid > 0) {
      auto it = std::find_if(running.begin(), running.end(), [&](const Child& c) { return c.pid == pid; });
      if (it == running.end()) continue;
      const SweepCase& c = *it->sweep_case;
      running.erase(it);
      std::error_code ignored;
      fs::remove(threads_file(options.out, c), ignored);
      std::string status = run_status(case_directory(options.out, c));
      if (WIFSIGNALED(wstatus) && status != "finished")
        status = "failed: killed by signal " + std::to_string(WTERMSIG(wstatus));
      if (status != "finished") ++failed;
      done_seconds += c.config.time.duration_s;
      rows[c.index] = status == "finished" ? measured_row(c, options.out, status)
                                           : sweep_row(c.name, c.config, case_directory(options.out, c), status);
      write_results(options.out, rows);
      if (!options.quiet) {
        progress_line.finish();
        print_row(rows[c.index]);
      }
      if (!interrupted && next >= pending.size()) widen(options.out, jobs * threads, running, options.quiet);
      continue;
    }
    if (interrupted) {
      for (const Child& c : running) kill(c.pid, SIGTERM);
      for (const Child& c : running) waitpid(c.pid, nullptr, 0);
      progress_line.finish();
      std::fprintf(stderr, "flumelab sweep: interrupted; %zu cases in results.csv. The same command resumes "
                   "(finished cases are kept).\n", rows.size());
      return 1;
    }
    if (!options.quiet && progress_line.due()) {
      double progressed = done_seconds;
      for (const Child& c : running) progressed += simulated_so_far(case_directory(options.out, *c.sweep_case));
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double gained = progressed - resumed_seconds;
      const double eta = gained > 0.0 ? elapsed * (total_seconds - progressed) / gained : 0.0;
      char text[240];
      std::snprintf(text, sizeof text, "  sweep: %zu / %zu cases done (%d failed), %zu running | simulated %.1f / %.1f s | "
                    "elapsed %s | ETA %s",
                    rows.size(), cases.size(), failed, running.size(), progressed, total_seconds,
                    clock_text(elapsed).c_str(), gained > 0.0 ? clock_text(eta).c_str() : "--:--:--");
      progress_line.print(text);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  progress_line.finish();
  if (!options.quiet)
    std::fprintf(stderr, "flumelab sweep: %zu cases, %d failed; %s/results.csv\n", rows.size(), failed,
                 options.out.c_str());
  return failed > 0 ? 1 : 0;
}

// Several MPI ranks: each takes the next case from the shared counter and runs it in its own
// process (no fork under MPI); rank 0 gathers the rows and writes the table.
int run_on_ranks(const SweepOptions& options, const std::vector<const SweepCase*>& cases,
                 SweepRanks& ranks) {
  const int threads = apply_thread_count(options.threads > 0 ? options.threads : 1);
  std::ostringstream mine;
  int failed = 0;
  for (int index = ranks.take_next(); index < static_cast<int>(cases.size()); index = ranks.take_next()) {
    const SweepCase& c = *cases[index];
    SweepRow row;
    if (!c.invalid.empty()) {
      row = sweep_row(c.name, c.config, "", "invalid: " + c.invalid);
    } else if (case_state(options.out, c) == "finished") {
      row = measured_row(c, options.out, "finished");
    } else {
      std::string status = "finished";
      try {
        CaseRunOptions run_options;
        run_options.quiet = true;
        run_options.overwrite = true;
        run_options.threads = threads;
        if (case_state(options.out, c) == "resumable")
          resume_case(resume_config(case_directory(options.out, c), -1.0), case_directory(options.out, c), run_options);
        else
          run_case(c.config, case_directory(options.out, c), run_options);
      } catch (const std::exception& e) {
        status = std::string("failed: ") + e.what();
      }
      row = status == "finished" ? measured_row(c, options.out, status)
                                 : sweep_row(c.name, c.config, case_directory(options.out, c), status);
    }
    if (row.status != "finished") ++failed;
    if (!options.quiet) {
      std::fprintf(stderr, "rank %d:", ranks.rank());
      print_row(row);
    }
    mine << index << "\t" << (row.status == "finished" ? 1 : 0) << "\t" << format_sweep_row(row) << "\n";
  }
  const std::vector<std::string> parts = ranks.gather(mine.str());
  if (ranks.rank() != 0) return 0;
  // Each line: case index, 1 if finished, the row.
  std::map<int, std::string> lines;
  failed = 0;
  for (const std::string& part : parts) {
    std::istringstream in(part);
    std::string index, finished, line;
    while (std::getline(in, index, '\t') && std::getline(in, finished, '\t') && std::getline(in, line)) {
      lines[std::stoi(index)] = line;
      if (finished != "1") ++failed;
    }
  }
  write_results(options.out, lines);
  if (!options.quiet)
    std::fprintf(stderr, "flumelab sweep: %zu cases over %d ranks, %d failed; %s/results.csv\n", lines.size(), ranks.size(),
                 failed, options.out.c_str());
  return failed > 0 ? 1 : 0;
}

// --list: the grid with its linear-theory ratios and the design model's K_r, nothing run.
void list_cases(const SweepPlan& plan, const std::vector<const SweepCase*>& cases) {
  std::printf("sweep %s (%s): base %s, %zu cases\n", plan.name.c_str(), plan.description.c_str(),
              plan.base_preset.c_str(), cases.size());
  std::printf("%-10s", "case");
  for (const SweepAxis& axis : plan.axes) std::printf(" %26s", axis.key.c_str());
  std::printf(" %8s %8s %8s %9s\n", "B/L", "d/L", "H/L", "K_r model");
  for (const SweepCase* c : cases) {
    std::printf("%-10s", c->name.c_str());
    for (const SweepAxis& axis : plan.axes) std::printf(" %26s", axis_value(plan, *c, axis.key).c_str());
    if (!c->invalid.empty()) {
      std::printf("  invalid (see below)\n");
      continue;
    }
    const SweepRow row = sweep_row(c->name, c->config, "", "listed");
    const CaseDesignModel model = case_design_model(c->config);
    std::printf(" %8.3f %8.3f %8.4f %9s\n", row.B_over_L, row.d_over_L, row.H_over_L,
                model.applies ? format_number(std::round(model.result.reflection * 1000) / 1000).c_str() : "-");
  }
  for (const std::string& s : plan.invalid) std::printf("invalid: %s\n", s.c_str());
}

}  // namespace

int sweep_command(const SweepOptions& options) {
  SweepRanks ranks;
  if (SweepRanks::started_by_mpirun() && !SweepRanks::available()) {
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (size && std::atoi(size) > 1) {
      std::cerr << "flumelab sweep: this build has no MPI (install Debian's libopenmpi-dev and build again); "
                   "run it without mpirun\n";
      return 2;
    }
  }
  SweepPlan plan;
  std::vector<const SweepCase*> cases;
  bool ok = true;
  std::string problem;
  try {
    std::vector<std::string> overrides = options.overrides;
    if (options.duration >= 0.0) overrides.push_back("time.duration_s=" + format_number(options.duration));
    if (options.dp > 0.0) overrides.push_back("sph.dp_m=" + format_number(options.dp));
    plan = load_sweep(options.file, overrides);
    for (const SweepCase& c : plan.cases)
      if (options.limit <= 0 || c.index < options.limit) cases.push_back(&c);
    if (ranks.rank() == 0 && !options.list) {
      check_reuse_sources(options.out, options.reuse);
      prepare_directory(options.out, plan, cases);
      take_over_finished_cases(options.out, options.reuse, cases, options.quiet);
    }
  } catch (const PresetError& e) {
    ok = false;
    problem = e.what();
  }
  ok = ranks.broadcast(ok);
  if (ok && options.list) {
    if (ranks.rank() == 0) list_cases(plan, cases);
    return plan.invalid.empty() ? 0 : 1;
  }
  if (!ok) {
    if (ranks.rank() == 0) std::cerr << "flumelab sweep: bad input:\n" << problem << "\n";
    return 2;
  }
  if (!plan.invalid.empty() && ranks.rank() == 0 && !options.quiet)
    for (const std::string& s : plan.invalid) std::cerr << "flumelab sweep: invalid case, it is recorded and skipped: " << s << "\n";
  try {
    if (ranks.size() > 1) return run_on_ranks(options, cases, ranks);
    return run_locally(options, plan, cases);
  } catch (const std::exception& e) {
    std::cerr << "flumelab sweep: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace flumelab
