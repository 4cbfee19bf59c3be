// The user's data safe under failure and bad input: a full disk (a file-size limit stands in for
// it), corrupt models and datasets, inputs that are not regular files, datasets that are no
// training data. Every case ends with a message naming the file, the documented exit status, no
// crash, no hang, no temporary left behind and no half-written file under its final name.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/io/output_claim.hpp"
#include "overtake/io/snapshots.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/training/synthetic.hpp"

namespace overtake {
namespace {

namespace fs = std::filesystem;

using Result = testing::CliResult;

// `overtake ARGS` from the source folder, after `prefix` (a ulimit, say), with a time limit.
Result overtake(const std::string& args, const std::string& prefix = "") { return testing::run_overtake(args, prefix); }

// Writes at most `kib` KiB per file; SIGXFSZ ignored, so a write beyond fails as on a full disk.
std::string file_size_limit(int kib) { return "ulimit -f " + std::to_string(kib) + "; trap \"\" XFSZ;"; }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("overtake_test_reliability_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

class Cleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(fs::temp_directory_path() / ("overtake_test_reliability_" + std::to_string(::getpid()))); }
};
[[maybe_unused]] const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) out.push_back(e.path().string());
  return out;
}

// Every HDF5 file under `dir` opens and reads (no half-written file under a final name).
void expect_every_hdf5_file_whole(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".h5") continue;
    EXPECT_NO_THROW(io::h5::File::open_any(e.path())) << e.path();
  }
}

std::string default_model() { return std::string(OVERTAKE_SOURCE_DIR) + "/data/rom/default.h5"; }

TEST(FullDisk, ARomStudyStopsWithTheFileNamedAndLeavesNoTemporary) {
  for (int kib : {40, 400}) {  // the HDF5 file, then the CSV, cannot be written whole
    const fs::path out = scratch("run_" + std::to_string(kib));
    const Result r = overtake("run data/scenarios/paper_overtaking.yaml --out " + out.string(), file_size_limit(kib));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("size limit"), std::string::npos) << r.output;
    EXPECT_TRUE(temporaries_in(out).empty()) << temporaries_in(out).front();
    expect_every_hdf5_file_whole(out);
  }
}

TEST(FullDisk, AFullOrderRunStopsWithoutACrashAndKeepsNoHalfFile) {
  const fs::path out = scratch("fom");
  const Result r = overtake("fom data/scenarios/paper_overtaking.yaml --grid coarse --set time.step=0.004 --duration 0.3 "
                            "--set output.checkpoint_every_steps=25 --progress none --out " + out.string(),
                            file_size_limit(150));
  EXPECT_EQ(r.status, 1) << r.output;  // not 139: no crash in HDF5's exit handlers
  EXPECT_NE(r.output.find("size limit"), std::string::npos) << r.output;
  EXPECT_TRUE(temporaries_in(out).empty()) << temporaries_in(out).front();
  expect_every_hdf5_file_whole(out);
}

training::SyntheticDatasetOptions small_run(double wind, double spacing, std::uint32_t seed) {
  training::SyntheticDatasetOptions o;
  o.scenario = "wind" + std::to_string(static_cast<int>(wind)) + "_gap" + std::to_string(static_cast<int>(spacing * 10));
  o.crosswind_speed = wind;
  o.lateral_spacing = spacing;
  o.time_step = 0.02;
  o.nx = 16;
  o.ny = 8;
  o.n_stations = 24;
  o.seed = seed;
  o.coupling = "two-way";  // as a campaign's runs: the remainder library takes them
  return o;
}

// Two small synthetic datasets in `dir`, returned as a command-line list.
std::string two_datasets(const fs::path& dir, double x_over_L_end = 2.0) {
  std::string list;
  std::uint32_t seed = 1;
  for (double wind : {8.0, 12.0}) {
    training::SyntheticDatasetOptions o = small_run(wind, 1.0, seed++);
    o.x_over_L_end = x_over_L_end;
    const fs::path p = dir / (o.scenario + ".h5");
    training::make_synthetic_dataset(o, p);
    list.append(" ");
    list.append(p.string());
  }
  return list;
}

TEST(FullDisk, TrainingLeavesAWholeModelOrNone) {
  const fs::path dir = scratch("train_full");
  const std::string datasets = two_datasets(dir);
  const fs::path out = dir / "model";
  fs::create_directories(out);
  const Result r = overtake("train" + datasets + " --out " + (out / "m.h5").string() + " --rank 3 --progress none", file_size_limit(60));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(temporaries_in(out).empty()) << temporaries_in(out).front();
  EXPECT_FALSE(fs::exists(out / "m.h5")) << "a model was left although its outputs could not all be written";
  EXPECT_FALSE(fs::exists(out / "m.modes.h5"));
}

// The file offset of the first chunk of `dataset` in `file`.
haddr_t first_chunk_address(const fs::path& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t offset[2];
  unsigned mask = 0;
  haddr_t address = HADDR_UNDEF;
  hsize_t size = 0;
  H5Dget_chunk_info(d, space, 0, offset, &mask, &address, &size);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return address;
}

void flip_bit(const fs::path& file, std::uintmax_t offset, int bit) {
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  io.seekg(static_cast<std::streamoff>(offset));
  char byte = 0;
  io.read(&byte, 1);
  byte = static_cast<char>(byte ^ (1 << bit));
  io.seekp(static_cast<std::streamoff>(offset));
  io.write(&byte, 1);
}

TEST(Corruption, AFlippedBitInTheModelIsRefusedNamingTheArray) {
  const fs::path dir = scratch("flip");
  fs::copy_file(default_model(), dir / "m.h5");
  fs::copy_file(rom_io::modes_path_for(default_model()), dir / "m.modes.h5");
  const haddr_t address = first_chunk_address(dir / "m.h5", "/cars/car0/coefficient_map");
  ASSERT_NE(address, HADDR_UNDEF) << "the shipped model's arrays carry no checksummed chunks";
  flip_bit(dir / "m.h5", address + 5, 3);  // in car 1's mean drag coefficient's neighbourhood
  const Result r = overtake("run data/scenarios/paper_overtaking.yaml --rom " + (dir / "m.h5").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("checksum"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("coefficient_map"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "paper_overtaking_rom.h5"));
}

TEST(Corruption, AChangedModesFileIsRefusedWhenTheModelIsOpened) {
  const fs::path dir = scratch("modes");
  fs::copy_file(default_model(), dir / "m.h5");
  fs::copy_file(rom_io::modes_path_for(default_model()), dir / "m.modes.h5");
  flip_bit(dir / "m.modes.h5", fs::file_size(dir / "m.modes.h5") / 2, 0);
  const Result r = overtake("model info " + (dir / "m.h5").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("m.modes.h5: checksum mismatch"), std::string::npos) << r.output;
  fs::remove(dir / "m.modes.h5");
  const Result missing = overtake("model info " + (dir / "m.h5").string());
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("no such modes file"), std::string::npos) << missing.output;
}

TEST(BoundedInput, AFifoADeviceAndAFolderAreRefusedAtOnce) {
  const fs::path dir = scratch("special");
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);
  for (const std::string& file : {(dir / "fifo.yaml").string(), std::string("/dev/zero"), dir.string()}) {
    for (const std::string command : {"check ", "run ", "fom "}) {
      const Result r = overtake(command + file);
      EXPECT_EQ(r.status, 2) << command << file << ": " << r.output;
      EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
      if (file == dir.string())
        EXPECT_TRUE(r.output.find("folder") != std::string::npos || r.output.find("directory") != std::string::npos) << r.output;
      else
        EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
    }
  }
  const Result model = overtake("model info /dev/zero");
  EXPECT_EQ(model.status, 2) << model.output;
}

// Writes one NaN into `dataset` of `file` at the element `at` (rewriting its chunk's checksum, as
// a diverged or buggy writer would: the file is whole, its values are not).
void write_nan(const fs::path& file, const std::string& dataset, const std::vector<hsize_t>& at) {
  io::h5::Handle f(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  io::h5::Handle d(H5Dopen2(f.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
  io::h5::Handle space(H5Dget_space(d.get()), H5Sclose);
  const std::vector<hsize_t> count(at.size(), 1);
  H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, at.data(), nullptr, count.data(), nullptr);
  const hsize_t one = 1;
  io::h5::Handle memory(H5Screate_simple(1, &one, nullptr), H5Sclose);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT, &nan);
}

TEST(TrainingData, NonFiniteSnapshotsAreRefusedNamingTheDataset) {
  const fs::path dir = scratch("nan");
  const std::string datasets = two_datasets(dir);
  // One NaN in car 2's last snapshot (the first ones are the start-up, which training leaves out).
  const fs::path first = dir / "wind8_gap10.h5";
  const hsize_t snapshots = io::h5::File::open_any(first).group("cars").group("car2").group("snapshots").shape("u")[0];
  write_nan(first, "/cars/car2/snapshots/u", {snapshots - 1, 0, 0});
  const Result r = overtake("train" + datasets + " --out " + (dir / "m.h5").string() + " --rank 3 --progress none");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("wind8_gap10.h5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("non-finite"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "m.h5"));
}

void set_status(const fs::path& file, const std::string& status) {
  io::h5::Handle f(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  io::h5::Group root(io::h5::Handle(H5Gopen2(f.get(), "/", H5P_DEFAULT), H5Gclose), file.string(), "/");
  root.set_attribute("status", status);
}

TEST(TrainingData, RunsThatDidNotEndAreRefused) {
  for (const std::string status : {"diverged", "interrupted", "segment"}) {
    const fs::path dir = scratch("status_" + status);
    const std::string datasets = two_datasets(dir);
    set_status(dir / "wind12_gap10.h5", status);
    const Result r = overtake("train" + datasets + " --out " + (dir / "m.h5").string() + " --rank 3 --progress none");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("wind12_gap10.h5: status"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'" + status + "'"), std::string::npos) << r.output;
  }
}

TEST(TrainingData, RunsThatMissTheScoredWindowAreRefusedNotWrittenAsInfinity) {
  const fs::path dir = scratch("short");
  const std::string datasets = two_datasets(dir, -3.0);  // they end before X/L = -2
  const Result r = overtake("train" + datasets + " --out " + (dir / "m.h5").string() + " --rank 3 --progress none");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("-2 <= X/L <= 2"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "m.h5"));
}

TEST(TrainingData, ADatasetWithNonFiniteLoadsIsRefusedByEveryReader) {
  const fs::path dir = scratch("nan_loads");
  training::make_synthetic_dataset(small_run(10.0, 1.0, 3), dir / "d.h5");
  write_nan(dir / "d.h5", "/cars/car1/loads", {10, 1});
  const io::SnapshotReader reader(dir / "d.h5");
  try {
    (void)reader.loads(0);
    ADD_FAILURE() << "non-finite loads were read";
  } catch (const base::BadFile& e) {
    EXPECT_NE(std::string(e.what()).find("'/cars/car1/loads' holds non-finite values from row 10"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace overtake

namespace overtake {
namespace {

TEST(Outputs, AnEarlierRunIsKeptUnlessOverwriteIsGiven) {
  const fs::path out = scratch("again");
  const std::string run = "run data/scenarios/paper_overtaking.yaml --duration 0.5 --out " + out.string();
  ASSERT_EQ(overtake(run).status, 0);
  const auto before = fs::last_write_time(out / "paper_overtaking_rom.csv");
  const Result again = overtake(run);
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find("already holds"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(out / "paper_overtaking_rom.csv"), before);
  // A stale figure of the earlier run goes with --overwrite; plots off, none is written anew.
  const Result replaced = overtake(run + " --overwrite --set output.plots=false");
  EXPECT_EQ(replaced.status, 0) << replaced.output;
  EXPECT_FALSE(fs::exists(out / "forces_vs_XL.png"));
  EXPECT_TRUE(fs::exists(out / "paper_overtaking_rom.csv"));
}

TEST(Outputs, ASecondProcessWritingTheSameFolderIsRefusedAtOnce) {
  const fs::path out = scratch("busy");
  const io::OutputClaim held(out, "held", {}, false);  // as a sweep still running there would
  const Result r = overtake("sweep data/scenarios/sweep_example.yaml --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("another overtake process (pid " + std::to_string(::getpid()) + ")"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(out) || (fs::directory_iterator(out)->path().filename() == ".overtake.lock"));
}

TEST(Outputs, TrainingAgainReplacesTheWholeReport) {
  const fs::path dir = scratch("retrain");
  const std::string datasets = two_datasets(dir);
  const std::string train = "train" + datasets + " --out " + (dir / "m.h5").string() + " --rank 3 --progress none";
  ASSERT_EQ(overtake(train).status, 0);
  std::ofstream(dir / "m_report" / "heldout_7.png") << "a figure of an earlier model";
  EXPECT_EQ(overtake(train).status, 2);
  const Result r = overtake(train + " --overwrite");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "m_report" / "heldout_7.png"));
  EXPECT_TRUE(fs::exists(dir / "m_report" / "report.md"));
  EXPECT_NO_THROW(rom_io::read_model(dir / "m.h5"));
}

}  // namespace
}  // namespace overtake

namespace overtake {
namespace {

TEST(Resume, ATruncatedNewestCheckpointGivesWayToTheOneBefore) {
  const fs::path out = scratch("truncated");
  const std::string fom = "fom data/scenarios/paper_overtaking.yaml --grid coarse --set time.step=0.004 --duration 0.2 "
                          "--set output.checkpoint_every_steps=10 --progress none --out " + out.string();
  const Result stopped = overtake(fom + " --stop-after-steps 40");
  ASSERT_EQ(stopped.status, 130) << stopped.output;
  const fs::path newest = out / "paper_overtaking.checkpoints" / "checkpoint-000000040.h5";
  ASSERT_TRUE(fs::exists(newest)) << stopped.output;
  fs::resize_file(newest, fs::file_size(newest) / 2);
  const Result resumed = overtake(fom + " --resume");
  EXPECT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("checkpoint-000000040.h5"), std::string::npos) << resumed.output;
  EXPECT_NE(resumed.output.find("resumed from the checkpoint at step 30"), std::string::npos) << resumed.output;
  EXPECT_EQ(io::SnapshotReader(out / "paper_overtaking.h5").steps(), 50);
}

TEST(VehicleOnly, ARunNeedsNoLoad) {
  const fs::path out = scratch("no_load");
  std::ifstream in(std::string(OVERTAKE_SOURCE_DIR) + "/data/scenarios/vehicle_step_side_force.yaml");
  std::string text, line;
  bool in_loads = false;
  while (std::getline(in, line)) {  // the scenario without its loads
    if (line.rfind("loads:", 0) == 0) in_loads = true;
    else if (in_loads && !line.empty() && line[0] != ' ' && line[0] != '-' && line[0] != '#') in_loads = false;
    if (in_loads) continue;
    text.append(line);
    text.push_back('\n');
  }
  const fs::path file = fs::path(OVERTAKE_SOURCE_DIR) / "data/scenarios" / (".test_no_load_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << text;
  const Result r = overtake("vehicle " + file.string() + " --duration 0.2 --out " + out.string());
  fs::remove(file);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "vehicle.csv"));
}

}  // namespace
}  // namespace overtake

namespace overtake {
namespace {

// Every line of `output` that the command printed is searched for `text`.
::testing::AssertionResult says(const Result& r, int status, const std::string& text) {
  if (r.status == status && r.output.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected exit " << status << " and '" << text << "', got exit " << r.status << ":\n" << r.output;
}

const std::string kScenario = "data/scenarios/paper_overtaking.yaml";

TEST(BoundedInput, HugeStudiesTinyStepsAndLongTextsAreRefusedBeforeAnythingIsAllocated) {
  const fs::path dir = scratch("bounds");
  EXPECT_TRUE(says(overtake("check " + kScenario + " --set time.step=1e-12"), 2, "more than the 1e+07 a run may have"));
  EXPECT_TRUE(says(overtake("check " + kScenario + " --set time.step=1e-300"), 2, "time.step"));
  EXPECT_TRUE(says(overtake("check " + kScenario + " --set cars[0].vehicle=/dev/zero"), 2, "/dev/zero: is not a regular file"));
  {  // a sweep of 10^7 points: refused from the sizes of its lists
    std::ofstream s(dir / "huge.yaml");
    s << "kind: sweep\nname: huge\nbase: " << OVERTAKE_SOURCE_DIR << "/" << kScenario << "\ngrid:\n";
    for (const char* key : {"wind.speed", "cars[1].gap", "cars[1].speed", "cars[0].speed", "wind.blows_toward_deg", "cars[1].x_over_L", "cars[0].y"}) {
      s << "  " << key << ": [";
      for (int i = 0; i < 10; ++i) s << (i ? ", " : "") << 1 + i;
      s << "]\n";
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(says(overtake("check " + (dir / "huge.yaml").string()), 2, "expands to 10000000 runs"));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  {  // a description of 50 MB
    std::ofstream s(dir / "long.yaml");
    s << "kind: overtaking\nname: long\ndescription: " << std::string(50u << 20, 'x') << "\n";
  }
  EXPECT_TRUE(says(overtake("check " + (dir / "long.yaml").string()), 2, "more than the 4 MiB allowed"));
}

TEST(Check, MakesEveryCheckTheRunsMake) {
  const fs::path dir = scratch("check");
  // The time step against the coarse grid's Courant limit, as `fom` checks it.
  EXPECT_TRUE(says(overtake("check " + kScenario + " --grid coarse --set time.step=0.05"), 2, "a Courant number of about"));
  // A tire file without PDY1: the vehicle model is built, as `run` builds it.
  std::string tir, line;
  {
    std::ifstream in(std::string(OVERTAKE_SOURCE_DIR) + "/data/tires/sedan_pac2002.tir");
    while (std::getline(in, line))
      if (line.rfind("PDY1", 0) != 0) tir.append(line).push_back('\n');
  }
  std::ofstream(dir / "no_pdy1.tir") << tir;
  std::string spec;
  {
    std::ifstream in(std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml");
    while (std::getline(in, line)) spec.append(line).push_back('\n');
  }
  const std::string data = std::string(OVERTAKE_SOURCE_DIR) + "/data/";
  for (std::size_t p = spec.find("../"); p != std::string::npos; p = spec.find("../")) spec.replace(p, 3, data);
  spec.replace(spec.find(data + "tires/sedan_pac2002.tir"), (data + "tires/sedan_pac2002.tir").size(), (dir / "no_pdy1.tir").string());
  std::ofstream(dir / "sedan.yaml") << spec;
  EXPECT_TRUE(says(overtake("check " + kScenario + " --set cars[0].vehicle=" + (dir / "sedan.yaml").string()), 2, "no_pdy1.tir: [LATERAL_COEFFICIENTS] PDY1"));
  // Names that would become paths, CSV columns or HDF5 groups.
  for (const std::string name : {"a/b", ".", "..", "a,b"})
    EXPECT_TRUE(says(overtake("check " + kScenario + " --set 'cars[0].name=" + name + "'"), 2, "cars[0].name: expected a name"));
  // A key given twice.
  std::ofstream(dir / "twice.yaml") << "kind: overtaking\nname: a\nname: b\n";
  EXPECT_TRUE(says(overtake("check " + (dir / "twice.yaml").string()), 2, "name: the key is given twice (lines 2 and 3)"));
}

TEST(Messages, NameTheRealCause) {
  const fs::path dir = scratch("messages");
  EXPECT_TRUE(says(overtake("check " + kScenario + " --set cars[-1].gap=1"), 2, "the index '-1' is not a non-negative integer"));
  EXPECT_TRUE(says(overtake("check " + kScenario + " --set cars[7].gap=1"), 2, "no item 7 in list 'cars' (it has 2"));
  // A tire path at a file that is no tire file: refused without echoing it.
  std::string spec, line;
  {
    std::ifstream in(std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml");
    while (std::getline(in, line)) spec.append(line).push_back('\n');
  }
  const std::string data = std::string(OVERTAKE_SOURCE_DIR) + "/data/";
  for (std::size_t p = spec.find("../"); p != std::string::npos; p = spec.find("../")) spec.replace(p, 3, data);
  spec.replace(spec.find(data + "tires/sedan_pac2002.tir"), (data + "tires/sedan_pac2002.tir").size(), "/etc/passwd");
  std::ofstream(dir / "passwd.yaml") << spec;
  const Result passwd = overtake("check " + kScenario + " --set cars[0].vehicle=" + (dir / "passwd.yaml").string());
  EXPECT_TRUE(says(passwd, 2, "/etc/passwd: line 1: not a tire property file"));
  EXPECT_EQ(passwd.output.find("root:"), std::string::npos) << passwd.output;
  // A peak friction of 1e308 (and of 50) is named as such, not as an equilibrium that was not found.
  std::string tir;
  {
    std::ifstream in(std::string(OVERTAKE_SOURCE_DIR) + "/data/tires/sedan_pac2002.tir");
    while (std::getline(in, line)) tir.append(line.rfind("PDY1", 0) == 0 ? "PDY1 = 1e308" : line).push_back('\n');
  }
  std::ofstream(dir / "huge.tir") << tir;
  std::string huge = spec;
  huge.replace(huge.find("/etc/passwd"), std::string("/etc/passwd").size(), (dir / "huge.tir").string());
  std::ofstream(dir / "huge.yaml") << huge;
  EXPECT_TRUE(says(overtake("check " + kScenario + " --set cars[0].vehicle=" + (dir / "huge.yaml").string()), 2,
                   "PDY1 (line 122): expected a finite number below 1e9 in magnitude, got 1e+308"));
  for (std::size_t p = tir.find("PDY1 = 1e308"); p != std::string::npos; p = std::string::npos) tir.replace(p, 12, "PDY1 = 50");
  std::ofstream(dir / "huge.tir") << tir;
  EXPECT_TRUE(says(overtake("check " + kScenario + " --set cars[0].vehicle=" + (dir / "huge.yaml").string()), 2,
                   "expected a peak friction coefficient in (0, 5], got 50"));
  // A model whose envelope is not a number is a corrupt model, not a scenario without a partner.
  fs::copy_file(default_model(), dir / "m.h5");
  fs::copy_file(rom_io::modes_path_for(default_model()), dir / "m.modes.h5");
  {
    io::h5::Handle f(H5Fopen((dir / "m.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
    io::h5::Handle d(H5Dopen2(f.get(), "/cars/car0/envelope_min", H5P_DEFAULT), H5Dclose);
    std::vector<double> nan(11, std::numeric_limits<double>::quiet_NaN());
    H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, nan.data());
  }
  EXPECT_TRUE(says(overtake("run " + kScenario + " --rom " + (dir / "m.h5").string() + " --out " + (dir / "out").string()), 2,
                   "not a usable model: car 'car1': its envelope of feature 'x_over_L' is not a number"));
  // A folder where a file belongs.
  EXPECT_TRUE(says(overtake("model info " + dir.string()), 2, dir.string()));
}

}  // namespace
}  // namespace overtake

namespace overtake {
namespace {

TEST(TrainingData, AnOutOfRangeSnapshotStepIsNamedNotAnInternalError) {
  const fs::path dir = scratch("step");
  const std::string datasets = two_datasets(dir);
  {
    io::h5::Handle f(H5Fopen((dir / "wind8_gap10.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
    io::h5::Handle d(H5Dopen2(f.get(), "/cars/car1/snapshots/step", H5P_DEFAULT), H5Dclose);
    io::h5::Handle space(H5Dget_space(d.get()), H5Sclose);
    const hsize_t n = static_cast<hsize_t>(H5Sget_simple_extent_npoints(space.get()));
    std::vector<std::int64_t> steps(n);
    H5Dread(d.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps.data());
    steps.back() = 1000000;
    H5Dwrite(d.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps.data());
  }
  const Result r = overtake("train" + datasets + " --out " + (dir / "m.h5").string() + " --rank 3 --progress none");
  EXPECT_TRUE(says(r, 2, "wind8_gap10.h5: '/cars/car1/snapshots/step' holds step 1000000"));
  EXPECT_EQ(r.output.find("internal check failed"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace overtake

namespace overtake {
namespace {

// A van (7 m long, 2.2 m high) on a model trained for the 5 m sedan: refused, naming what
// differs, even where frontal area and wheelbase happen to match; accepted with the option.
TEST(Vehicles, ABodyTheModelWasNotTrainedForIsRefusedSayingWhatDiffers) {
  const fs::path dir = scratch("van");
  std::string spec, line;
  {
    std::ifstream in(std::string(OVERTAKE_SOURCE_DIR) + "/data/vehicles/sedan.yaml");
    while (std::getline(in, line)) spec.append(line).push_back('\n');
  }
  const std::string data = std::string(OVERTAKE_SOURCE_DIR) + "/data/";
  for (std::size_t p = spec.find("../"); p != std::string::npos; p = spec.find("../")) spec.replace(p, 3, data);
  spec.replace(spec.find("  length: 5.0"), 13, "  length: 7.0");
  spec.replace(spec.find("  height: 1.45"), 14, "  height: 2.2");
  std::ofstream(dir / "van.yaml") << spec;
  const std::string run = "run " + kScenario + " --duration 0.2 --set cars[1].vehicle=" + (dir / "van.yaml").string() + " --out " + (dir / "out").string();
  const Result refused = overtake(run);
  EXPECT_TRUE(says(refused, 2, "car 'car2' is not the vehicle"));
  EXPECT_NE(refused.output.find("length 7 m (the model's 5 m)"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("height 2.2 m (the model's 1.45 m)"), std::string::npos) << refused.output;
  EXPECT_TRUE(says(overtake(run + " --allow-other-vehicle"), 0, "car2"));

  // The sedan's dimensions on another plan-view outline (one point moved 5 cm): refused too.
  std::string outline;
  {
    std::ifstream in(data + "geometry/sedan_outline.csv");
    bool moved = false;
    while (std::getline(in, line)) {
      if (!moved && !line.empty() && line[0] != '#' && line.find(',') != std::string::npos && line[0] != 'x') {
        line = std::to_string(std::stod(line) + 0.05) + line.substr(line.find(','));
        moved = true;
      }
      outline.append(line).push_back('\n');
    }
  }
  std::ofstream(dir / "other_outline.csv") << outline;
  std::string other = spec;
  other.replace(other.find("  length: 7.0"), 13, "  length: 5.0");
  other.replace(other.find("  height: 2.2"), 13, "  height: 1.45");
  other.replace(other.find(data + "geometry/sedan_outline.csv"), (data + "geometry/sedan_outline.csv").size(), (dir / "other_outline.csv").string());
  std::ofstream(dir / "other.yaml") << other;
  const Result outline_refused = overtake("run " + kScenario + " --duration 0.2 --set cars[1].vehicle=" + (dir / "other.yaml").string() +
                                          " --out " + (dir / "out2").string());
  EXPECT_TRUE(says(outline_refused, 2, "plan-view outline other_outline.csv"));

  // The sedan's dimensions and outline on another surface (one byte of the STL changed): refused.
  {
    std::ifstream in(data + "geometry/sedan.stl", std::ios::binary);
    std::string stl((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(stl.size(), 200u);
    stl[stl.size() - 20] = static_cast<char>(stl[stl.size() - 20] ^ 0x01);
    std::ofstream(dir / "other.stl", std::ios::binary) << stl;
  }
  std::string surface = spec;
  surface.replace(surface.find("  length: 7.0"), 13, "  length: 5.0");
  surface.replace(surface.find("  height: 2.2"), 13, "  height: 1.45");
  surface.replace(surface.find(data + "geometry/sedan.stl"), (data + "geometry/sedan.stl").size(), (dir / "other.stl").string());
  std::ofstream(dir / "surface.yaml") << surface;
  const Result surface_refused = overtake("run " + kScenario + " --duration 0.2 --set cars[1].vehicle=" + (dir / "surface.yaml").string() +
                                          " --out " + (dir / "out3").string());
  EXPECT_TRUE(says(surface_refused, 2, "surface other.stl"));
  EXPECT_EQ(surface_refused.output.find("plan-view outline"), std::string::npos) << surface_refused.output;
}

}  // namespace
}  // namespace overtake
