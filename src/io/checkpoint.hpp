// Checkpoints: binary records of a run's state (sizes as 64-bit integers, values as doubles, host byte
// order) after a 16-byte magic and before an 8-byte trailer (the file's size), written atomically (a temporary file,
// fsync, rename), read back with checks that name the file. One format for every checkpoint of bfsi: `bfsi flow`'s
// solver state and `bfsi run`'s whole coupled state.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace bfsi::io {

/// Streams records into `path`.tmp; commit() makes it `path` atomically. Until then an earlier
/// `path` stays intact: a process killed while writing leaves the previous checkpoint behind.
class CheckpointWriter {
 public:
  /// `magic`: the file kind, at most 15 characters ("bfsi-run-ckpt-1"). Throws core::RuntimeError.
  CheckpointWriter(std::filesystem::path path, std::string_view magic);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  void integer(std::int64_t value);
  void real(double value);
  void boolean(bool value) { integer(value ? 1 : 0); }
  void reals(const std::vector<double>& values);
  void vector(const Vector& values);
  void vector2(const Vector2& value);
  void vector3(const Vector3& value);
  void vectors(const std::vector<Vector3>& values);
  void vectors2(const std::vector<Vector2>& values);
  void text(const std::string& value);
  /// A named record: the reader checks the name (read_tag), so that a misplaced field is an error.
  void tag(std::string_view name) { text(std::string(name)); }

  /// Flushes, fsyncs and renames the temporary file into place; returns the bytes written.
  std::uintmax_t commit();

  /// Test hook: when the environment variable BFSI_TEST_KILL_IN_CHECKPOINT is n > 0, the n-th
  /// commit of the process keeps only the first half of its temporary file and raises SIGKILL:
  /// a process killed in the middle of writing a checkpoint.
  static constexpr const char* kKillHook = "BFSI_TEST_KILL_IN_CHECKPOINT";

 private:
  void raw(const void* data, std::size_t bytes);
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  std::FILE* file_ = nullptr;
  std::uintmax_t bytes_ = 0;
};

/// Reads the records of a checkpoint; every failure is a core::InputError naming the file.
class CheckpointReader {
 public:
  /// Opens `path` and checks its magic and its trailer (a file cut short is refused at once); `what`
  /// names the kind in the error ("a bfsi run checkpoint"). A magic "kind-N" is the format N of a kind:
  /// a file of the same kind in another format is refused as such ("... in format 1 (written by another
  /// version of bfsi); this bfsi reads format 2 ...").
  CheckpointReader(std::filesystem::path path, std::string_view magic, std::string_view what);

  std::int64_t integer();
  double real();
  bool boolean() { return integer() != 0; }
  std::vector<double> reals();
  /// The values, which must be `expected` many ("... holds 10 values of `what` where this case needs 12").
  std::vector<double> reals(std::size_t expected, std::string_view what);
  Vector vector();
  Vector vector(Eigen::Index expected, std::string_view what);
  Vector2 vector2();
  Vector3 vector3();
  std::vector<Vector3> vectors(std::size_t expected, std::string_view what);
  std::vector<Vector2> vectors2();
  std::string text();
  /// Reads a tag written by CheckpointWriter::tag and checks it is `name`.
  void read_tag(std::string_view name);

  const std::filesystem::path& path() const { return path_; }
  /// An input error "PATH: message".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  void raw(void* data, std::size_t bytes);
  std::size_t count();
  std::filesystem::path path_;
  std::ifstream in_;
  std::uintmax_t size_ = 0;      ///< of the records, without the trailer
  std::uintmax_t position_ = 0;  ///< bytes read
};

}  // namespace bfsi::io
