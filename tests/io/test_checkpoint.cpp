// Checkpoint records: a round trip of every kind, atomic replacement, and one input error naming the file
// for a file that is not a checkpoint, is truncated, or has its records out of place.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/checkpoint.hpp"

namespace {

namespace fs = std::filesystem;
using bfsi::Vector;
using bfsi::Vector2;
using bfsi::Vector3;
using bfsi::io::CheckpointReader;
using bfsi::io::CheckpointWriter;

fs::path scratch() {
  const auto dir = fs::temp_directory_path() / ("bfsi_test_checkpoint_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

void write_sample(const fs::path& file, double value) {
  CheckpointWriter out(file, "test-ckpt-v1");
  out.tag("first");
  out.integer(-42);
  out.real(value);
  out.boolean(true);
  out.reals({1.0, 2.5, -0.0});
  Vector v(3);
  v << 1e-300, 3.0, -7.25;
  out.vector(v);
  out.vector2(Vector2(1.0, 2.0));
  out.vector3(Vector3(4.0, 5.0, 6.0));
  out.vectors({Vector3(1, 2, 3), Vector3(-1, -2, -3)});
  out.vectors2({Vector2(0.5, 0.25)});
  out.text("strip.length = 0.45\n");
  out.tag("end");
  EXPECT_GT(out.commit(), 16u);
}

TEST(Checkpoint, EveryRecordReadsBackBitwise) {
  const auto file = scratch() / "sample.bin";
  const double value = 0.1 + 0.2;
  write_sample(file, value);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  CheckpointReader in(file, "test-ckpt-v1", "a test checkpoint");
  in.read_tag("first");
  EXPECT_EQ(in.integer(), -42);
  EXPECT_EQ(in.real(), value);
  EXPECT_TRUE(in.boolean());
  EXPECT_EQ(in.reals(3, "values"), (std::vector<double>{1.0, 2.5, -0.0}));
  const Vector v = in.vector(3, "a vector");
  EXPECT_EQ(v(0), 1e-300);
  EXPECT_EQ(v(2), -7.25);
  EXPECT_EQ(in.vector2(), Vector2(1.0, 2.0));
  EXPECT_EQ(in.vector3(), Vector3(4.0, 5.0, 6.0));
  EXPECT_EQ(in.vectors(2, "vectors")[1], Vector3(-1, -2, -3));
  EXPECT_EQ(in.vectors2()[0], Vector2(0.5, 0.25));
  EXPECT_EQ(in.text(), "strip.length = 0.45\n");
  in.read_tag("end");
}

TEST(Checkpoint, AnAbandonedWriteKeepsThePreviousCheckpoint) {
  const auto file = scratch() / "kept.bin";
  write_sample(file, 1.0);
  {
    CheckpointWriter out(file, "test-ckpt-v1");
    out.tag("first");
    out.integer(7);  // no commit: an exception in the middle of a save
  }
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  CheckpointReader in(file, "test-ckpt-v1", "a test checkpoint");
  in.read_tag("first");
  EXPECT_EQ(in.integer(), -42);
}

TEST(Checkpoint, BadFilesAreInputErrorsNamingTheFile) {
  const auto dir = scratch();
  const auto file = dir / "bad.bin";
  write_sample(file, 1.0);
  const auto expect_error = [&](const auto& read, const std::string& fragment) {
    try {
      read();
      ADD_FAILURE() << "no error; expected " << fragment;
    } catch (const bfsi::core::InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(file.filename().string()), std::string::npos) << message;
      EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
  };
  expect_error([&] { CheckpointReader(file, "other-ckpt-v1", "another kind of checkpoint"); },
               "not another kind of checkpoint");
  // The same kind in another format version says so.
  expect_error([&] { CheckpointReader(file, "test-ckpt-v2", "a test checkpoint"); },
               "a test checkpoint in format v1 (written by another version of bfsi); this bfsi reads format v2");
  expect_error(
      [&] {
        CheckpointReader in(file, "test-ckpt-v1", "a test checkpoint");
        in.read_tag("second");
      },
      "'first' where 'second' belongs");
  expect_error(
      [&] {
        CheckpointReader in(file, "test-ckpt-v1", "a test checkpoint");
        in.read_tag("first");
        in.integer();
        in.real();
        in.boolean();
        in.reals(4, "four values");
      },
      "3 values of four values");
  fs::resize_file(file, fs::file_size(file) - 5);
  expect_error(
      [&] {
        CheckpointReader in(file, "test-ckpt-v1", "a test checkpoint");
        in.read_tag("first");
        for (int i = 0; i < 3; ++i) in.integer();
        in.reals();
        in.vector();
        in.vector2();
        in.vector3();
        in.vectors(2, "vectors");
        in.vectors2();
        in.text();
        in.read_tag("end");
      },
      "truncated");
  std::ofstream(file) << "not a checkpoint";
  expect_error([&] { CheckpointReader(file, "test-ckpt-v1", "a test checkpoint"); }, "not a test checkpoint");
  EXPECT_THROW(CheckpointReader(dir / "missing.bin", "test-ckpt-v1", "x"), bfsi::core::InputError);
}

}  // namespace
