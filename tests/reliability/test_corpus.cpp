// A corpus of bad inputs: mutations of the shipped scenario, vehicle spec, tire property file,
// default model and a dataset, each given to the command that reads it. Every one must end in
// exit status 2 with a message naming the mutated file: no crash, no hang (a time limit kills
// one), no other status. The mutations are deterministic, each of a kind no valid file has:
// an unknown key, a mapping or list where a number or name belongs, a value that is not a
// number, one flipped bit in an array's data, a file cut short, an attribute out of its range.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "overtake/io/hdf5.hpp"
#include "overtake/rom_io/model_file.hpp"
#include "overtake/training/synthetic.hpp"

namespace overtake {
namespace {

namespace fs = std::filesystem;

using Result = testing::CliResult;

Result overtake(const std::string& args) { return testing::run_overtake(args, "", 60); }

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) {
    out.append(l);
    out.push_back('\n');
  }
  return out;
}

// A copy of data/ in a scratch folder, so that the mutants' relative paths resolve as the
// originals' do; removed when the tests end.
const fs::path& corpus_root() {
  static const fs::path root = [] {
    const fs::path r = fs::temp_directory_path() / ("overtake_test_corpus_" + std::to_string(::getpid()));
    fs::remove_all(r);
    fs::create_directories(r);
    fs::copy(fs::path(OVERTAKE_SOURCE_DIR) / "data", r / "data", fs::copy_options::recursive);
    return r;
  }();
  return root;
}

class Cleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(fs::temp_directory_path() / ("overtake_test_corpus_" + std::to_string(::getpid()))); }
};
[[maybe_unused]] const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

// Mutations of a YAML file, line by line: on every `key: value` line whose value is a scalar,
// the key misspelt (an unknown key) and the value replaced by a mapping.
std::vector<std::string> yaml_mutants(const std::string& text) {
  std::vector<std::string> out;
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const std::size_t first = l.find_first_not_of(" -");
    if (first == std::string::npos || l[first] == '#') continue;
    const std::size_t colon = l.find(": ", first);
    if (colon == std::string::npos) continue;
    const std::string value = l.substr(colon + 2, l.find(" #", colon) == std::string::npos ? std::string::npos : l.find(" #", colon) - colon - 2);
    if (value.empty() || value[0] == '{' || value[0] == '[' || value[0] == '|' || value[0] == '>') continue;
    std::vector<std::string> m = lines;
    m[i] = l.substr(0, colon) + "_misspelt: " + value;
    out.push_back(joined(m));
    m[i] = l.substr(0, colon) + ": {unexpected: mapping}";
    out.push_back(joined(m));
  }
  return out;
}

struct Tally {
  int cases = 0;
  std::vector<std::string> failures;
  void expect(const Result& r, const fs::path& file, const std::string& what) {
    ++cases;
    if (r.status == 2 && r.output.find(file.filename().string()) != std::string::npos) return;
    failures.push_back(what + " (" + file.string() + "): exit " + std::to_string(r.status) + ": " + r.output.substr(0, 300));
  }
  void report(int at_least) const {
    std::printf("[ corpus   ] %d mutants\n", cases);
    EXPECT_GE(cases, at_least);
    for (std::size_t i = 0; i < std::min<std::size_t>(failures.size(), 10); ++i) ADD_FAILURE() << failures[i];
    EXPECT_TRUE(failures.empty()) << failures.size() << " of " << cases << " mutants were not refused as bad input naming the file";
  }
};

TEST(Corpus, MutatedScenariosAreRefusedNamingTheFile) {
  const fs::path dir = corpus_root() / "data" / "scenarios";
  const std::vector<std::string> mutants = yaml_mutants(read_text(dir / "paper_overtaking.yaml"));
  Tally t;
  for (std::size_t k = 0; k < mutants.size(); ++k) {
    const fs::path file = dir / ("mutant_" + std::to_string(k) + ".yaml");
    std::ofstream(file) << mutants[k];
    t.expect(overtake("check " + file.string()), file, "scenario mutant " + std::to_string(k));
  }
  t.report(50);
}

TEST(Corpus, MutatedVehicleSpecsAreRefusedNamingTheFile) {
  const fs::path dir = corpus_root() / "data" / "vehicles";
  const std::vector<std::string> mutants = yaml_mutants(read_text(dir / "sedan.yaml"));
  const fs::path scenario = corpus_root() / "data" / "scenarios" / "paper_overtaking.yaml";
  Tally t;
  for (std::size_t k = 0; k < mutants.size(); ++k) {
    const fs::path file = dir / ("mutant_" + std::to_string(k) + ".yaml");
    std::ofstream(file) << mutants[k];
    t.expect(overtake("check " + scenario.string() + " --set cars[0].vehicle=" + file.string()), file, "vehicle mutant " + std::to_string(k));
  }
  t.report(60);
}

TEST(Corpus, MutatedTirePropertyFilesAreRefusedNamingTheFile) {
  const fs::path tires = corpus_root() / "data" / "tires";
  const fs::path vehicles = corpus_root() / "data" / "vehicles";
  const fs::path scenario = corpus_root() / "data" / "scenarios" / "paper_overtaking.yaml";
  const std::vector<std::string> lines = lines_of(read_text(tires / "sedan_pac2002.tir"));
  const std::string spec = read_text(vehicles / "sedan.yaml");
  Tally t;
  int k = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::size_t eq = lines[i].find('=');
    if (eq == std::string::npos || lines[i][0] == '$' || lines[i][0] == '!') continue;
    // The value made a word: refused wherever the tire model reads the key (a number, or the
    // file format's name).
    std::vector<std::string> m = lines;
    m[i] = lines[i].substr(0, eq) + "= not_a_number";
    const fs::path tir = tires / ("mutant_" + std::to_string(k) + ".tir");
    std::ofstream(tir) << joined(m);
    std::string s = spec;
    s.replace(s.find("sedan_pac2002.tir"), std::string("sedan_pac2002.tir").size(), tir.filename().string());
    const fs::path vehicle = vehicles / ("tire_mutant_" + std::to_string(k) + ".yaml");
    std::ofstream(vehicle) << s;
    const Result r = overtake("check " + scenario.string() + " --set cars[0].vehicle=" + vehicle.string());
    // A key the tire model does not read (a header field, a coefficient of another model
    // version) is ignored, as MF-Tyre readers do: such a mutant runs (exit 0) and is not counted.
    if (r.status != 0 || r.output.find(tir.filename().string()) != std::string::npos) t.expect(r, tir, "tire mutant " + std::to_string(k));
    ++k;
  }
  t.report(60);
}

// Data offsets of the first chunk of every numeric array in an HDF5 file.
std::vector<std::pair<std::string, haddr_t>> array_chunks(const fs::path& file) {
  struct Visit {
    std::vector<std::pair<std::string, haddr_t>> out;
  } v;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5Ovisit(
      f, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t loc, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        if (info->type != H5O_TYPE_DATASET) return 0;
        const hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
        const hid_t type = H5Dget_type(d);
        const hid_t space = H5Dget_space(d);
        hsize_t chunks = 0;
        if ((H5Tget_class(type) == H5T_FLOAT || H5Tget_class(type) == H5T_INTEGER) && H5Dget_num_chunks(d, space, &chunks) >= 0 && chunks > 0) {
          std::array<hsize_t, 8> offset{};
          unsigned mask = 0;
          haddr_t address = HADDR_UNDEF;
          hsize_t size = 0;
          if (H5Dget_chunk_info(d, space, 0, offset.data(), &mask, &address, &size) >= 0 && size > 4)
            static_cast<Visit*>(data)->out.emplace_back(name, address + size / 2);
        }
        H5Sclose(space);
        H5Tclose(type);
        H5Dclose(d);
        return 0;
      },
      &v);
  H5Fclose(f);
  return v.out;
}

void flip(const fs::path& file, std::uintmax_t offset) {
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  io.seekg(static_cast<std::streamoff>(offset));
  char byte = 0;
  io.read(&byte, 1);
  byte = static_cast<char>(byte ^ 0x10);
  io.seekp(static_cast<std::streamoff>(offset));
  io.write(&byte, 1);
}

void set_attribute(const fs::path& file, const std::string& object, const std::string& name, double value) {
  io::h5::Handle f(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  io::h5::Group root(io::h5::Handle(H5Gopen2(f.get(), "/", H5P_DEFAULT), H5Gclose), file.string(), "/");
  if (name == "n_cars" || name == "dimension" || name == "snapshot_every_steps")
    root.set_attribute(name, static_cast<std::int64_t>(value), object);
  else
    root.set_attribute(name, value, object);
}

TEST(Corpus, CorruptModelsAreRefusedNamingTheFile) {
  const fs::path dir = corpus_root() / "models";
  fs::create_directories(dir);
  const fs::path model = corpus_root() / "data" / "rom" / "default.h5";
  const fs::path modes = rom_io::modes_path_for(model);
  Tally t;
  int k = 0;
  auto fresh = [&](const std::string& what) {
    const fs::path m = dir / ("mutant_" + std::to_string(k++) + ".h5");
    fs::copy_file(model, m, fs::copy_options::overwrite_existing);
    fs::copy_file(modes, rom_io::modes_path_for(m), fs::copy_options::overwrite_existing);
    (void)what;
    return m;
  };
  for (const auto& [name, offset] : array_chunks(model)) {  // one bit of every array of the model
    const fs::path m = fresh(name);
    flip(m, offset);
    t.expect(overtake("model info " + m.string()), m, "model array " + name);
  }
  for (const auto& [name, offset] : array_chunks(modes)) {  // and of its modes file
    const fs::path m = fresh(name);
    flip(rom_io::modes_path_for(m), offset);
    t.expect(overtake("model info " + m.string()), rom_io::modes_path_for(m), "modes array " + name);
  }
  for (const double fraction : {0.0, 0.01, 0.25, 0.5, 0.9, 0.999}) {  // cut short
    const fs::path m = fresh("truncated");
    fs::resize_file(m, static_cast<std::uintmax_t>(fraction * static_cast<double>(fs::file_size(m))));
    t.expect(overtake("model info " + m.string()), m, "model truncated");
  }
  for (const auto& [object, name, value] : std::vector<std::tuple<std::string, std::string, double>>{
           {"", "time_step", -1.0}, {"", "time_step", 0.0}, {"", "reference_length", -5.0}, {"", "n_cars", 7},
           {"cars/car0", "frontal_area", -1.0}, {"cars/car1", "wheelbase", 0.0}}) {
    const fs::path m = fresh(name);
    set_attribute(m, object, name, value);
    t.expect(overtake("model info " + m.string()), m, "model attribute " + name);
  }
  t.report(40);
}

TEST(Corpus, CorruptDatasetsAreRefusedNamingTheFile) {
  const fs::path dir = corpus_root() / "datasets";
  fs::create_directories(dir);
  training::SyntheticDatasetOptions o;
  o.time_step = 0.02;
  o.nx = 12;
  o.ny = 6;
  o.n_stations = 16;
  o.coupling = "two-way";
  const fs::path good = dir / "good.h5";
  training::make_synthetic_dataset(o, good);
  o.crosswind_speed = 12.0;
  o.scenario = "other";
  const fs::path other = dir / "other.h5";
  training::make_synthetic_dataset(o, other);
  Tally t;
  int k = 0;
  auto train = [&](const fs::path& d) {
    return overtake("train " + d.string() + " " + other.string() + " --out " + (dir / ("model_" + std::to_string(k) + ".h5")).string() +
                    " --rank 2 --no-cross-validation --progress none");
  };
  auto fresh = [&] {
    const fs::path d = dir / ("mutant_" + std::to_string(k++) + ".h5");
    fs::copy_file(good, d, fs::copy_options::overwrite_existing);
    return d;
  };
  for (const auto& [name, offset] : array_chunks(good)) {
    const fs::path d = fresh();
    flip(d, offset);
    t.expect(train(d), d, "dataset array " + name);
  }
  for (const double fraction : {0.0, 0.1, 0.5, 0.95}) {
    const fs::path d = fresh();
    fs::resize_file(d, static_cast<std::uintmax_t>(fraction * static_cast<double>(fs::file_size(d))));
    t.expect(train(d), d, "dataset truncated");
  }
  for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{
           {"time_step", 0.0}, {"time_step", -0.01}, {"density", -1.0}, {"reference_length", 0.0}, {"dimension", 7}, {"snapshot_every_steps", 0}}) {
    const fs::path d = fresh();
    set_attribute(d, "", name, value);
    t.expect(train(d), d, "dataset attribute " + name);
  }
  t.report(30);
}

}  // namespace
}  // namespace overtake
