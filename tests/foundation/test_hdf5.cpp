// HDF5 layer: round trip of every type, schema checks, corrupt files, and atomic writes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "overtake/base/error.hpp"
#include "overtake/io/hdf5.hpp"

namespace fs = std::filesystem;
using namespace overtake::base;
using namespace overtake::io;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("overtake_test_hdf5_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  fs::remove(p);
  return p;
}

bool has_temporaries(const fs::path& final_path) {
  for (const auto& e : fs::directory_iterator(final_path.parent_path()))
    if (e.path().filename().string().rfind(final_path.filename().string() + ".tmp-", 0) == 0) return true;
  return false;
}

const h5::FileIdentity kIdentity{"overtake.test", 2, "kind: test\nvalue: 1\n"};

}  // namespace

TEST(Hdf5, RoundTripOfEveryType) {
  const fs::path path = scratch("roundtrip.h5");
  const std::vector<double> d{1.5, -2.25, 1e-300, 3.0e300};
  const std::vector<float> f{1.5f, -0.125f};
  const std::vector<std::int32_t> i32{-7, 0, 2147483647};
  const std::vector<std::int64_t> i64{-9000000000000LL, 42};
  const std::vector<std::uint8_t> u8{0, 1, 255};
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  Eigen::MatrixXf mf(3, 2);
  mf << 1, 2, 3, 4, 5, 6;
  {
    h5::File file = h5::File::create(path, kIdentity);
    {
    h5::Group g = file.create_group("data");
    g.write("d", std::span<const double>(d), "m/s");
    g.write("f", std::span<const float>(f));
    g.write("i32", std::span<const std::int32_t>(i32));
    g.write("i64", std::span<const std::int64_t>(i64));
    g.write("u8", std::span<const std::uint8_t>(u8), "1");
    g.write("m", m, "Pa");
    g.write("mf", mf);
    g.write_string("s", "h\xC3\xA9llo");
    g.write_strings("ss", {"a", "", "ccc"});
    g.set_attribute("pi", 3.14159);
    g.set_attribute("count", std::int64_t{7});
    g.set_attribute("label", "car1");
    const std::vector<double> v{1.0, 2.0};
    g.set_attribute("vec", std::span<const double>(v));
    g.set_attribute("names", std::vector<std::string>{"x", "y"}, "d");
    }  // groups are closed before the file is committed
    file.commit();
  }
  h5::File file = h5::File::open(path, "overtake.test", 2);
  EXPECT_EQ(file.schema(), "overtake.test");
  EXPECT_EQ(file.schema_version(), 2);
  EXPECT_EQ(file.attribute_string("build_version"), std::string(h5::build_version()));
  EXPECT_FALSE(file.attribute_string("created_utc").empty());
  EXPECT_EQ(file.read_string("configuration"), kIdentity.configuration);
  h5::Group g = file.group("data");
  EXPECT_EQ(g.read_doubles("d"), d);
  EXPECT_EQ(g.read_floats("f"), f);
  EXPECT_EQ(g.read_int32("i32"), i32);
  EXPECT_EQ(g.read_int64("i64"), i64);
  EXPECT_EQ(g.read_uint8("u8"), u8);
  EXPECT_EQ(g.read_matrix("m"), m);
  EXPECT_EQ(g.read_matrix_float("mf"), mf);
  EXPECT_EQ((g.shape("m")), (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(g.read_string("s"), "h\xC3\xA9llo");
  EXPECT_EQ(g.read_strings("ss"), (std::vector<std::string>{"a", "", "ccc"}));
  EXPECT_EQ(g.attribute_string("units", "d"), "m/s");
  EXPECT_EQ(g.attribute_string("units", "m"), "Pa");
  EXPECT_DOUBLE_EQ(g.attribute_double("pi"), 3.14159);
  EXPECT_EQ(g.attribute_int("count"), 7);
  EXPECT_EQ(g.attribute_string("label"), "car1");
  EXPECT_EQ(g.attribute_doubles("vec"), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(g.attribute_strings("names", "d"), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(file.children(), (std::vector<std::string>{"configuration", "data"}));
}

TEST(Hdf5, LargeDatasetsAreCompressedAndExact) {
  const fs::path path = scratch("large.h5");
  std::vector<double> big(200000);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<double>(i % 100) * 0.5;
  {
    h5::File file = h5::File::create(path, kIdentity);
    file.write("big", std::span<const double>(big));
    file.commit();
  }
  EXPECT_LT(fs::file_size(path), big.size() * sizeof(double) / 4);  // repetitive data compresses
  EXPECT_EQ(h5::File::open(path, "overtake.test", 2).read_doubles("big"), big);
}

TEST(Hdf5, TimeSeriesAppendsAcrossChunks) {
  const fs::path path = scratch("series.h5");
  {
    h5::File file = h5::File::create(path, kIdentity);
    h5::TimeSeries ts = file.create_time_series("forces", {"t", "Fx", "Fy"}, {"s", "N", "N"}, 16);
    for (int i = 0; i < 100; ++i) {
      const double row[3] = {i * 1e-3, -1.0 * i, 2.0 * i};
      ts.append(row);
    }
    EXPECT_EQ(ts.rows(), 100u);
    ts.close();  // released before commit
    EXPECT_THROW(ts.append(std::span<const double>(std::vector<double>{1, 2, 3})), InternalError);
    file.commit();
  }
  h5::File file = h5::File::open(path, "overtake.test", 2);
  const Eigen::MatrixXd m = file.read_matrix("forces");
  ASSERT_EQ(m.rows(), 100);
  ASSERT_EQ(m.cols(), 3);
  EXPECT_DOUBLE_EQ(m(99, 0), 0.099);
  EXPECT_DOUBLE_EQ(m(57, 2), 114.0);
  EXPECT_EQ(file.attribute_strings("columns", "forces"), (std::vector<std::string>{"t", "Fx", "Fy"}));
  EXPECT_EQ(file.attribute_strings("units", "forces"), (std::vector<std::string>{"s", "N", "N"}));
}

TEST(Hdf5, SchemaAndVersionAreChecked) {
  const fs::path path = scratch("schema.h5");
  {
    h5::File file = h5::File::create(path, kIdentity);
    file.commit();
  }
  try {
    h5::File::open(path, "overtake.rom", 1);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("holds schema 'overtake.test', expected 'overtake.rom'"), std::string::npos) << e.what();
  }
  try {
    h5::File::open(path, "overtake.test", 1);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("version 2 is not supported"), std::string::npos) << e.what();
  }
}

TEST(Hdf5, WrongTypesAndMissingObjectsAreClearErrors) {
  const fs::path path = scratch("types.h5");
  {
    h5::File file = h5::File::create(path, kIdentity);
    const std::vector<std::int32_t> v{1, 2};
    file.write("ints", std::span<const std::int32_t>(v));
    file.commit();
  }
  h5::File file = h5::File::open(path, "overtake.test", 2);
  try {
    file.read_doubles("ints");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("'/ints' holds integer values, expected floating-point"), std::string::npos) << e.what();
  }
  try {
    file.read_doubles("nothing");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("missing dataset '/nothing'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(file.attribute_double("absent"), FileError);
  EXPECT_THROW(file.read_matrix("ints"), FileError);
}

TEST(Hdf5, CorruptAndTruncatedFilesAreRefused) {
  const fs::path garbage = scratch("garbage.h5");
  { std::ofstream(garbage) << "this is not an HDF5 file at all"; }
  try {
    h5::File::open(garbage, "overtake.test", 2);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos) << e.what();
  }
  const fs::path truncated = scratch("truncated.h5");
  {
    h5::File file = h5::File::create(truncated, kIdentity);
    std::vector<double> big(100000, 1.0);
    file.write("big", std::span<const double>(big));
    file.commit();
  }
  fs::resize_file(truncated, fs::file_size(truncated) / 3);
  EXPECT_THROW(
      {
        h5::File f = h5::File::open(truncated, "overtake.test", 2);
        (void)f.read_doubles("big");
      },
      FileError);
  EXPECT_THROW(h5::File::open(scratch("absent.h5"), "overtake.test", 2), FileError);
}

TEST(Hdf5, AFileNotCommittedLeavesNothingUnderItsFinalName) {
  const fs::path path = scratch("abandoned.h5");
  {
    h5::File file = h5::File::create(path, kIdentity);
    EXPECT_TRUE(fs::exists(file.temporary_path()));
    EXPECT_FALSE(fs::exists(path));
    // destroyed without commit(), e.g. by an exception unwinding the writer
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(has_temporaries(path));
}

TEST(Hdf5, AKilledWriterLeavesNoFileUnderTheFinalName) {
  const fs::path path = scratch("killed.h5");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    h5::File file = h5::File::create(path, kIdentity);
    h5::TimeSeries ts = file.create_time_series("x", {"a"}, {"1"}, 8);
    for (int i = 0; i < 1000; ++i) {
      const double v = i;
      ts.append(std::span<const double>(&v, 1));
    }
    file.flush();
    ::raise(SIGKILL);  // dies mid-write: no destructor, no commit
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(has_temporaries(path));  // only the temporary name is left behind
}

TEST(Hdf5, CommitReplacesAnEarlierFileAtomically) {
  const fs::path path = scratch("replace.h5");
  for (int version = 1; version <= 2; ++version) {
    h5::File file = h5::File::create(path, {"overtake.test", version, ""});
    file.commit();
  }
  EXPECT_EQ(h5::File::open(path, "overtake.test", 2).schema_version(), 2);
  EXPECT_FALSE(has_temporaries(path));
}
