// Checkpoints and resume through the executable: SIGTERM and resume to the same bits on 1 and 2
// threads, SIGKILL at random moments (also inside checkpoint writes) with run.h5 readable after
// each, and run.h5 read back with the HDF5 C API alone (and h5py where it is installed).
#include "app/command_line_helpers.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using flumelab::testing::read;
using flumelab::testing::run;
using flumelab::testing::scratch;

namespace {

const std::string& tiny = flumelab::testing::tiny_preset;

// Starts the executable with `arguments`, its output in `log`.
pid_t start(const std::vector<std::string>& arguments, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      ::close(fd);
    }
    std::vector<std::string> all = {FLUMELAB_EXECUTABLE};
    all.insert(all.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(FLUMELAB_EXECUTABLE, argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A number of RUN_DIR/summary.json (fails the test when the key is missing).
double summary_number(const fs::path& run_directory, const std::string& key) {
  const std::string text = read(run_directory / "summary.json");
  const std::size_t at = text.find("\"" + key + "\": ");
  INFO(text);
  REQUIRE(at != std::string::npos);
  return std::stod(text.substr(at + key.size() + 4));
}

std::size_t lines(const fs::path& path) {
  const std::string text = read(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// ---- an HDF5 reader that shares no code with the writer ----------------------------------------

struct Dataset {
  bool ok = false;
  std::vector<hsize_t> dims;
  std::vector<double> values;
};

Dataset read_dataset(hid_t file, const std::string& path) {
  Dataset d;
  if (H5Lexists(file, path.substr(0, path.find('/', 1)).c_str(), H5P_DEFAULT) <= 0) return d;
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (set < 0) return d;
  const hid_t space = H5Dget_space(set);
  const int rank = H5Sget_simple_extent_ndims(space);
  d.dims.resize(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, d.dims.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t v : d.dims) n *= v;
  d.values.resize(n);
  d.ok = n == 0 || H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data()) >= 0;
  H5Sclose(space);
  H5Dclose(set);
  return d;
}

std::vector<std::string> string_list_attribute(hid_t file, const std::string& object, const std::string& name) {
  std::vector<std::string> out;
  const hid_t o = H5Oopen(file, object.c_str(), H5P_DEFAULT);
  if (o < 0) return out;
  const hid_t a = H5Aopen(o, name.c_str(), H5P_DEFAULT);
  if (a >= 0) {
    const hid_t space = H5Aget_space(a);
    std::vector<char*> p(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    if (!p.empty() && H5Aread(a, type, p.data()) >= 0)
      for (char* s : p) {
        out.emplace_back(s ? s : "");
        H5free_memory(s);
      }
    H5Tclose(type);
    H5Sclose(space);
    H5Aclose(a);
  }
  H5Oclose(o);
  return out;
}

// The datasets of the final checkpoint's state, as raw bytes read back by HDF5, by name.
std::map<std::string, std::vector<char>> checkpoint_state(const fs::path& file_path) {
  std::map<std::string, std::vector<char>> state;
  const hid_t file = H5Fopen(file_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return state;
  struct Walk {
    static herr_t visit(hid_t group, const char* name, const H5O_info_t* info, void* data) {
      if (info->type != H5O_TYPE_DATASET) return 0;
      auto* out = static_cast<std::map<std::string, std::vector<char>>*>(data);
      const hid_t set = H5Dopen2(group, name, H5P_DEFAULT);
      const hid_t type = H5Dget_type(set);
      const hid_t native = H5Tget_native_type(type, H5T_DIR_ASCEND);
      const hid_t space = H5Dget_space(set);
      const hssize_t n = H5Sget_simple_extent_npoints(space);
      std::vector<char> bytes(static_cast<std::size_t>(n) * H5Tget_size(native));
      if (n > 0 && H5Tget_class(type) != H5T_STRING) H5Dread(set, native, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
      (*out)[name] = std::move(bytes);
      H5Sclose(space);
      H5Tclose(native);
      H5Tclose(type);
      H5Dclose(set);
      return 0;
    }
  };
  const hid_t group = H5Gopen2(file, "/checkpoint/state", H5P_DEFAULT);
  if (group >= 0) {
    H5Ovisit(group, H5_INDEX_NAME, H5_ITER_INC, Walk::visit, &state);
    H5Gclose(group);
  }
  H5Fclose(file);
  return state;
}

// The outputs two runs must share bit for bit: the CSV series and the final state.
void require_same_run(const fs::path& a, const fs::path& b) {
  for (const char* f : {"energy.csv", "probes/wave_gauges.csv", "probes/pressure.csv", "probes/wavemaker.csv",
                        "probes/velocity.csv"}) {
    if (!fs::exists(a / f)) continue;
    INFO(f);
    REQUIRE(read(a / f) == read(b / f));
  }
  const auto state_a = checkpoint_state(a / "checkpoint.h5"), state_b = checkpoint_state(b / "checkpoint.h5");
  REQUIRE(state_a.size() > 20);
  REQUIRE(state_a == state_b);
}

}  // namespace

TEST_CASE("run --resume after SIGTERM continues to the same bits on 1 and 2 threads", "[slow]") {
  const fs::path dir = scratch("resume_sigterm");
  const std::string common = tiny + " --checkpoint-every 0.25 --no-vtu --quiet";
  REQUIRE(run("run " + common + " --duration 1.0 --threads 1 --out " + (dir / "reference").string()).code == 0);
  for (int threads : {1, 2}) {
    const fs::path out = dir / ("threads" + std::to_string(threads));
    const pid_t pid = start({"run", tiny, "--duration", "1.0", "--checkpoint-every", "0.25", "--no-vtu", "--quiet",
                             "--threads", std::to_string(threads), "--out", out.string()},
                            dir / "log.txt");
    // Stop it between outputs 0.4 and 0.6 s: after a checkpoint, before the next.
    while (lines(out / "energy.csv") < 22) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(37));  // a step between two outputs
    kill(pid, SIGTERM);
    REQUIRE(wait_exit(pid) == 1);
    const std::string status = read(out / "status.json");
    INFO(status);
    REQUIRE(status.find("\"interrupted\"") != std::string::npos);
    REQUIRE(status.find("flumelab run --resume") != std::string::npos);
    REQUIRE(lines(out / "energy.csv") < lines(dir / "reference" / "energy.csv"));
    const auto resumed = run("run --resume " + out.string() + " --quiet --threads " + std::to_string(threads));
    INFO(resumed.output);
    REQUIRE(resumed.code == 0);
    require_same_run(dir / "reference", out);
    std::printf("SIGTERM at %s, resumed on %d threads: energy, probes and final state equal to the uninterrupted run\n",
                status.substr(status.find("t = "), status.find(")") - status.find("t = ") + 1).c_str(), threads);
  }
  // Resuming a finished run to a later time continues it like a longer run.
  REQUIRE(run("run " + common + " --threads 2 --duration 1.5 --out " + (dir / "longer").string()).code == 0);
  const double first_total = summary_number(dir / "reference", "total_wall_s");
  REQUIRE(run("run --resume " + (dir / "reference").string() + " --duration 1.5 --quiet --threads 2").code == 0);
  require_same_run(dir / "longer", dir / "reference");
  // The summary's total wall time counts both parts (the checkpoint carries the first part's).
  const double part = summary_number(dir / "reference", "wall_s");
  const double total = summary_number(dir / "reference", "total_wall_s");
  std::printf("wall time: first part %.3f s, resumed part %.3f s, total %.3f s\n", first_total, part, total);
  CHECK(first_total > 0.0);
  CHECK(total == Approx(first_total + part).margin(0.5));
}

TEST_CASE("SIGKILL at random moments: run.h5 stays readable and the run resumes to the same bits", "[slow]") {
  const fs::path dir = scratch("resume_sigkill");
  const std::vector<std::string> base = {"run", tiny, "--duration", "0.6", "--checkpoint-every", "0.04", "--no-vtu",
                                         "--quiet", "--threads", "2"};
  auto with_out = [&](const fs::path& out) {
    auto a = base;
    a.insert(a.end(), {"--out", out.string()});
    return a;
  };
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(wait_exit(start(with_out(dir / "reference"), dir / "reference.log")) == 0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Dataset reference_rows = [&] {
    const hid_t f = H5Fopen((dir / "reference" / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(f >= 0);
    Dataset d = read_dataset(f, "/probes/wave_gauges/values");
    H5Fclose(f);
    return d;
  }();
  REQUIRE(reference_rows.ok);
  std::mt19937 random(20261218);
  std::uniform_real_distribution<double> moment(0.05 * wall, 0.95 * wall);
  std::printf("kill | moment (s) | on disk at the kill | run.h5 rows (matching) | resumed equal\n");
  int during_checkpoint = 0;
  for (int k = 0; k < 9; ++k) {
    const fs::path out = dir / ("kill" + std::to_string(k));
    const pid_t pid = start(with_out(out), dir / "kill.log");
    const auto begin = std::chrono::steady_clock::now();
    const bool in_checkpoint = k % 3 == 2;  // every third: the moment a checkpoint write is under way
    double at = 0.0;
    if (in_checkpoint) {
      // Wait for a checkpoint write that starts after the first third of the run, and kill inside it.
      while (true) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        if (t > 0.3 * wall && fs::exists(out / "checkpoint.h5.tmp")) break;
        if (t > 3.0 * wall) break;
      }
    } else {
      std::this_thread::sleep_for(std::chrono::duration<double>(moment(random)));
    }
    const bool tmp_seen = fs::exists(out / "checkpoint.h5.tmp");
    kill(pid, SIGKILL);
    at = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    wait_exit(pid);
    if (tmp_seen) ++during_checkpoint;
    // What was on disk: the checkpoint's time and run.h5's probe rows, read with the C API.
    std::string on_disk = fs::exists(out / "checkpoint.h5") ? "checkpoint" : "no checkpoint";
    if (tmp_seen) on_disk += " + checkpoint.h5.tmp";
    std::size_t rows = 0, matching = 0;
    if (fs::exists(out / "run.h5")) {
      const hid_t f = H5Fopen((out / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      REQUIRE(f >= 0);  // readable whatever the moment
      const Dataset time = read_dataset(f, "/probes/wave_gauges/time");
      const Dataset values = read_dataset(f, "/probes/wave_gauges/values");
      REQUIRE(time.ok);
      REQUIRE(values.ok);
      REQUIRE(values.dims.size() == 2);
      REQUIRE(values.dims[0] == time.dims[0]);
      rows = values.dims[0];
      for (std::size_t v = 0; v < values.values.size() && v < reference_rows.values.size(); ++v)
        if (values.values[v] == reference_rows.values[v]) ++matching;
      matching /= values.dims[1];
      REQUIRE(matching == rows);  // the rows up to the last flush are the uninterrupted run's
      H5Fclose(f);
    } else {
      on_disk += ", no run.h5 yet";
    }
    // Resume from the checkpoint, or start again when the kill came before the first one.
    int code = 0;
    if (fs::exists(out / "checkpoint.h5")) {
      code = run("run --resume " + out.string() + " --quiet --threads 2").code;
    } else {
      REQUIRE(run("run --resume " + out.string() + " --quiet").code == 2);
      auto again = with_out(out);
      again.push_back("--overwrite");
      code = wait_exit(start(again, dir / "again.log"));
    }
    REQUIRE(code == 0);
    require_same_run(dir / "reference", out);
    std::printf("%4d | %10.3f | %-40s | %6zu (%zu) | yes\n", k, at, on_disk.c_str(), rows, matching);
    fs::remove_all(out);
  }
  std::printf("%d of 9 kills inside a checkpoint write\n", during_checkpoint);
  REQUIRE(during_checkpoint >= 2);
}

TEST_CASE("run.h5 read with the HDF5 C API alone and with h5py", "[slow]") {
  const fs::path dir = scratch("run_h5_reader");
  const fs::path out = dir / "run";
  REQUIRE(run("run " + tiny + " --duration 0.3 --quiet --threads 2 --out " + out.string()).code == 0);
  const hid_t f = H5Fopen((out / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  // The probe table against its CSV: same rows, same columns, same numbers (CSV keeps 9 digits).
  const Dataset time = read_dataset(f, "/probes/wave_gauges/time");
  const Dataset values = read_dataset(f, "/probes/wave_gauges/values");
  const auto columns = string_list_attribute(f, "/probes/wave_gauges/values", "columns");
  const auto units = string_list_attribute(f, "/probes/wave_gauges/values", "units");
  REQUIRE(time.ok);
  REQUIRE(values.ok);
  REQUIRE(time.dims == std::vector<hsize_t>{16});  // outputs 0, 0.02, ..., 0.3
  REQUIRE(values.dims.size() == 2);
  REQUIRE(values.dims[1] == columns.size());
  REQUIRE(units.size() == columns.size());
  const std::string csv = read(out / "probes" / "wave_gauges.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  std::string expected = "time_s";
  for (const auto& c : columns) expected += "," + c;
  REQUIRE(header == expected);
  REQUIRE(units[0] == "m");
  std::istringstream rows(csv.substr(csv.find('\n') + 1));
  std::string line;
  std::size_t r = 0;
  while (std::getline(rows, line)) {
    std::istringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ',');
    REQUIRE(std::stod(cell) == Approx(time.values[r]).epsilon(1e-8));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::getline(cells, cell, ',');
      REQUIRE(std::stod(cell) == Approx(values.values[r * columns.size() + c]).epsilon(1e-8).margin(1e-12));
    }
    ++r;
  }
  REQUIRE(r == 16);
  // Snapshots through the external links: positions (particles x 2) at the snapshot's time.
  const Dataset position = read_dataset(f, "/snapshots/00003/position");
  REQUIRE(position.ok);
  REQUIRE(position.dims == std::vector<hsize_t>{2316, 2});
  const Dataset times = read_dataset(f, "/snapshot_times");
  REQUIRE(times.dims == std::vector<hsize_t>{16});
  REQUIRE(times.values[3] == Approx(0.06));
  const Dataset checkpoint_time = read_dataset(f, "/checkpoint/state/time");
  REQUIRE(checkpoint_time.ok);
  REQUIRE(checkpoint_time.values[0] == Approx(0.3));
  H5Fclose(f);
  std::printf("C API: /probes/wave_gauges %llu x %zu, /snapshots/00003/position %llu x 2, checkpoint at %.2f s\n",
              static_cast<unsigned long long>(time.dims[0]), columns.size(),
              static_cast<unsigned long long>(position.dims[0]), checkpoint_time.values[0]);

  // export --h5: the same data in one file, the links replaced by the objects themselves.
  const fs::path packed = dir / "packed.h5";
  REQUIRE(run("export " + out.string() + " --h5 " + packed.string() + " --quiet").code == 0);
  REQUIRE(run("export " + out.string() + " --h5 " + packed.string() + " --quiet").code == 2);  // never over a file
  fs::rename(out / "snapshots", dir / "snapshots-away");  // nothing may come from the run's own files now
  const hid_t p = H5Fopen(packed.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(p >= 0);
  H5L_info_t link;
  REQUIRE(H5Lget_info(p, "/snapshots/00003", &link, H5P_DEFAULT) >= 0);
  CHECK(link.type == H5L_TYPE_HARD);
  const Dataset packed_position = read_dataset(p, "/snapshots/00003/position");
  REQUIRE(packed_position.ok);
  CHECK(packed_position.values == position.values);
  CHECK(read_dataset(p, "/probes/wave_gauges/values").values == values.values);
  CHECK(read_dataset(p, "/checkpoint/state/time").values == checkpoint_time.values);
  H5Fclose(p);
  fs::rename(dir / "snapshots-away", out / "snapshots");
  std::printf("export --h5: %.2f MB in one file, snapshots and checkpoint copied in\n", fs::file_size(packed) / 1e6);

  if (std::system("/usr/bin/python3 -c 'import h5py' > /dev/null 2>&1") != 0) {
    WARN("python3-h5py is not installed: the h5py check did not run");
    return;
  }
  const fs::path script = dir / "check.py";
  std::ofstream(script) << "import h5py, sys\n"
                           "f = h5py.File(sys.argv[1], 'r')\n"
                           "v = f['probes/wave_gauges/values']\n"
                           "assert v.shape == (16, len(v.attrs['columns'])), v.shape\n"
                           "assert f['snapshots/00003/position'].shape == (2316, 2)\n"
                           "assert abs(f['snapshots/00003'].attrs['time_s'] - 0.06) < 1e-12\n"
                           "assert 'tiny-perforated-caisson' in f['meta/preset_toml'][()].decode()\n"
                           "assert f['checkpoint'].attrs['time_s'] == f['checkpoint/state/time'][0]\n"
                           "print('h5py:', v.shape, list(v.attrs['columns'])[:2], f.attrs['flumelab_version'])\n";
  const auto h5py = std::system(("/usr/bin/python3 " + script.string() + " " + (out / "run.h5").string()).c_str());
  REQUIRE(h5py == 0);
}

namespace {

// A small tmpfs at `path` (root only); false where this machine does not allow it.
bool mount_tmpfs(const fs::path& path, const std::string& options) {
  fs::create_directories(path);
  return std::system(("mount -t tmpfs -o " + options + " tmpfs " + path.string() + " > /dev/null 2>&1").c_str()) == 0;
}

void unmount(const fs::path& path) { std::system(("umount " + path.string() + " > /dev/null 2>&1").c_str()); }

}  // namespace

TEST_CASE("A full disk and an unwritable folder are reported with the path and earlier data stays readable",
          "[slow]") {
  const fs::path dir = scratch("full_disk");
  const fs::path full = dir / "full", locked = dir / "locked";
  // Where the disk fills decides which write fails first: a VTU file, a snapshot's or run.h5's
  // HDF5 close (HDF5 1.10 then leaves the file half closed, and its exit handler crashed on it), or
  // the creation of the next file. A sweep of sizes meets each of them.
  for (int kilobytes = 800; kilobytes <= 1600; kilobytes += 50) {
    if (!mount_tmpfs(full, "size=" + std::to_string(kilobytes) + "k")) {
      WARN("cannot mount a tmpfs here (not root?): the full-disk check did not run");
      return;
    }
    const auto result = run("run " + tiny + " --duration 1.0 --threads 2 --quiet --out " + (full / "run").string());
    INFO(kilobytes << " kB tmpfs: " << result.output);
    CHECK(result.code == 1);
    CHECK(result.output.find((full / "run").string()) != std::string::npos);
    CHECK(result.output.find("No space left on device") != std::string::npos);
    const std::size_t last = result.output.rfind("flumelab run");
    std::printf("full disk (%d kB tmpfs): exit %d, %s", kilobytes, result.code,
                last == std::string::npos ? result.output.c_str() : result.output.substr(last).c_str());
    // What was written before the disk filled: the last whole run.h5 opens and its rows are intact.
    if (fs::exists(full / "run" / "run.h5")) {
      const hid_t f = H5Fopen((full / "run" / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      CHECK(f >= 0);
      if (f >= 0) {
        const Dataset values = read_dataset(f, "/probes/wave_gauges/values");
        CHECK(values.ok);
        std::printf("  run.h5 opens, /probes/wave_gauges holds %llu rows\n",
                    values.dims.empty() ? 0ULL : static_cast<unsigned long long>(values.dims[0]));
        H5Fclose(f);
      }
    }
    CHECK(read(full / "run" / "preset.toml").find("[sph]") != std::string::npos);
    unmount(full);
  }

  REQUIRE(mount_tmpfs(locked, "ro,size=64k"));
  const auto refused = run("run " + tiny + " --duration 0.1 --quiet --out " + (locked / "run").string());
  INFO(refused.output);
  CHECK(refused.code == 2);
  CHECK(refused.output.find((locked / "run").string()) != std::string::npos);
  std::printf("read-only folder: exit %d, %s", refused.code, refused.output.c_str());
  unmount(locked);
}

TEST_CASE("A folder that holds the user's files is refused and left as it was", "[cli]") {
  const fs::path dir = scratch("user_files");
  const fs::path folder = dir / "mine";
  fs::create_directories(folder / "plots");
  fs::create_directories(folder / "vtu");
  for (const char* f : {"plots/figure1.txt", "vtu/mine.vtu", "run.pvd", "notes.txt"})
    std::ofstream(folder / f) << "the user's " << f << "\n";
  for (const char* flag : {"", " --overwrite"}) {
    const auto result = run("run " + tiny + " --duration 0.05 --quiet --out " + folder.string() + flag);
    INFO(result.output);
    CHECK(result.code == 2);
    CHECK(result.output.find("holds no flumelab run") != std::string::npos);
    for (const char* f : {"plots/figure1.txt", "vtu/mine.vtu", "run.pvd", "notes.txt"})
      CHECK(read(folder / f) == std::string("the user's ") + f + "\n");
  }
  // `run mycase/preset.toml --out mycase` must not overwrite the preset it reads.
  const fs::path mycase = dir / "mycase";
  fs::create_directories(mycase);
  fs::copy_file(tiny, mycase / "preset.toml");
  const std::string preset_text = read(mycase / "preset.toml");
  CHECK(run("run " + (mycase / "preset.toml").string() + " --duration 0.05 --quiet --out " + mycase.string()).code == 2);
  CHECK(read(mycase / "preset.toml") == preset_text);
  // --overwrite replaces a run completely: no stale probe file, no old summary; other files stay.
  const fs::path earlier = dir / "earlier";
  REQUIRE(run("run " + tiny + " --duration 0.05 --quiet --no-vtu --out " + earlier.string()).code == 0);
  std::ofstream(earlier / "probes" / "stale.csv") << "old\n";
  std::ofstream(earlier / "notes.txt") << "mine\n";
  REQUIRE(run("run " + tiny + " --duration 0.05 --quiet --no-vtu --out " + earlier.string()).code == 2);
  REQUIRE(run("run " + tiny + " --duration 0.05 --quiet --no-vtu --overwrite --out " + earlier.string()).code == 0);
  CHECK_FALSE(fs::exists(earlier / "probes" / "stale.csv"));
  CHECK(read(earlier / "notes.txt") == "mine\n");
}
