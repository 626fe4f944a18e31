// Checkpoints: binary records written atomically, read back with checks.
#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"

namespace bfsi::io {
namespace {

constexpr std::size_t kMagicSize = 16;

std::atomic<long> g_commits{0};

/// Makes a rename in `folder` durable (the directory entry), best effort.
void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

CheckpointWriter::CheckpointWriter(std::filesystem::path path, std::string_view magic)
    : path_(std::move(path)), temporary_(path_.string() + ".tmp") {
  BFSI_REQUIRE(magic.size() < kMagicSize, core::LogicError("CheckpointWriter: magic longer than 15 characters"));
  std::error_code ec;
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ec);
  file_ = std::fopen(temporary_.c_str(), "wb");
  BFSI_REQUIRE(file_ != nullptr,
               core::RuntimeError(fmt::format("{}: cannot write the checkpoint", temporary_.string())));
  char header[kMagicSize] = {};
  std::memcpy(header, magic.data(), magic.size());
  raw(header, sizeof header);
}

CheckpointWriter::~CheckpointWriter() {
  if (file_ == nullptr) return;  // committed
  std::fclose(file_);
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);  // an abandoned write (an exception) leaves no temporary behind
}

void CheckpointWriter::raw(const void* data, std::size_t bytes) {
  if (bytes == 0) return;
  if (std::fwrite(data, 1, bytes, file_) != bytes) {
    throw core::RuntimeError(fmt::format("{}: writing the checkpoint failed (disk full?)", temporary_.string()));
  }
  bytes_ += bytes;
}

void CheckpointWriter::integer(std::int64_t value) {
  raw(&value, sizeof value);
}
void CheckpointWriter::real(double value) {
  raw(&value, sizeof value);
}
void CheckpointWriter::reals(const std::vector<double>& values) {
  integer(static_cast<std::int64_t>(values.size()));
  raw(values.data(), values.size() * sizeof(double));
}
void CheckpointWriter::vector(const Vector& values) {
  integer(values.size());
  raw(values.data(), static_cast<std::size_t>(values.size()) * sizeof(double));
}
void CheckpointWriter::vector2(const Vector2& value) {
  real(value.x());
  real(value.y());
}
void CheckpointWriter::vector3(const Vector3& value) {
  for (int k = 0; k < 3; ++k) real(value[k]);
}
void CheckpointWriter::vectors(const std::vector<Vector3>& values) {
  integer(static_cast<std::int64_t>(values.size()));
  for (const Vector3& x : values) vector3(x);
}
void CheckpointWriter::vectors2(const std::vector<Vector2>& values) {
  integer(static_cast<std::int64_t>(values.size()));
  for (const Vector2& x : values) vector2(x);
}
void CheckpointWriter::text(const std::string& value) {
  integer(static_cast<std::int64_t>(value.size()));
  raw(value.data(), value.size());
}

std::uintmax_t CheckpointWriter::commit() {
  BFSI_REQUIRE(file_ != nullptr, core::LogicError("CheckpointWriter::commit called twice"));
  integer(static_cast<std::int64_t>(bytes_ + sizeof(std::int64_t)));  // the trailer: the file's whole size
  const bool flushed = std::fflush(file_) == 0;
  const long kill_at = [] {
    const char* hook = std::getenv(kKillHook);
    return hook != nullptr ? std::atol(hook) : 0L;
  }();
  if (kill_at > 0 && ++g_commits == kill_at) {
    // The test hook: a process killed half-way through writing its checkpoint.
    if (::ftruncate(fileno(file_), static_cast<off_t>(bytes_ / 2)) == 0) ::fsync(fileno(file_));
    std::raise(SIGKILL);
  }
  const bool synced = ::fsync(fileno(file_)) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  std::error_code ec;
  if (!flushed || !synced || !closed) {
    std::filesystem::remove(temporary_, ec);
    throw core::RuntimeError(fmt::format("{}: writing the checkpoint failed (disk full?)", temporary_.string()));
  }
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) {
    std::filesystem::remove(temporary_, ec);
    throw core::RuntimeError(fmt::format("{}: cannot rename the checkpoint into place", path_.string()));
  }
  sync_folder(path_.parent_path());
  return bytes_;
}

CheckpointReader::CheckpointReader(std::filesystem::path path, std::string_view magic, std::string_view what)
    : path_(std::move(path)), in_(path_, std::ios::binary) {
  BFSI_REQUIRE(in_.good(), core::InputError(fmt::format("{}: no checkpoint there (cannot open it)", path_.string())));
  std::error_code ec;
  size_ = std::filesystem::file_size(path_, ec);
  char header[kMagicSize] = {};
  in_.read(header, sizeof header);
  char expected[kMagicSize] = {};
  std::memcpy(expected, magic.data(), std::min(magic.size(), kMagicSize - 1));
  if (!in_.good()) fail(fmt::format("not {}", what));
  if (std::memcmp(header, expected, kMagicSize) != 0) {
    // "kind-N": the same kind in another format version (an older or newer bfsi) says so.
    const std::string found(header, strnlen(header, kMagicSize));
    const std::string wanted(expected);
    const auto dash = wanted.rfind('-');
    if (dash != std::string::npos && found.size() > dash + 1 && found.compare(0, dash + 1, wanted, 0, dash + 1) == 0) {
      fail(
          fmt::format("{} in format {} (written by another version of bfsi); this bfsi reads format {}: it cannot be "
                      "continued, run the case again from the start",
                      what, found.substr(dash + 1), wanted.substr(dash + 1)));
    }
    fail(fmt::format("not {}", what));
  }
  // The trailer: a file cut short (a write that never finished, a copy that failed) is refused whole,
  // before any of its records is believed.
  std::int64_t trailer = 0;
  if (size_ >= kMagicSize + sizeof trailer) {
    in_.seekg(static_cast<std::streamoff>(size_ - sizeof trailer));
    in_.read(reinterpret_cast<char*>(&trailer), sizeof trailer);
    in_.seekg(static_cast<std::streamoff>(kMagicSize));
  }
  if (!in_.good() || trailer != static_cast<std::int64_t>(size_)) {
    fail(fmt::format("the checkpoint is truncated ({} bytes; an incomplete write)", size_));
  }
  size_ -= sizeof trailer;
  position_ = kMagicSize;
}

void CheckpointReader::fail(const std::string& message) const {
  throw core::InputError(fmt::format("{}: {}", path_.string(), message));
}

void CheckpointReader::raw(void* data, std::size_t bytes) {
  if (bytes == 0) return;
  if (position_ + bytes > size_) fail("the checkpoint is truncated (a record runs past its end)");
  in_.read(static_cast<char*>(data), static_cast<std::streamsize>(bytes));
  position_ += bytes;
  if (!in_.good()) fail("the checkpoint is truncated");
}

std::size_t CheckpointReader::count() {
  const std::int64_t n = integer();
  // Every counted item is at least one byte: a count beyond the file's size is a corrupt file, not an
  // allocation to try.
  if (n < 0 || static_cast<std::uintmax_t>(n) > size_) fail("the checkpoint is corrupt (a record's size)");
  return static_cast<std::size_t>(n);
}

std::int64_t CheckpointReader::integer() {
  std::int64_t v = 0;
  raw(&v, sizeof v);
  return v;
}
double CheckpointReader::real() {
  double v = 0.0;
  raw(&v, sizeof v);
  return v;
}
std::vector<double> CheckpointReader::reals() {
  std::vector<double> v(count());
  raw(v.data(), v.size() * sizeof(double));
  return v;
}
std::vector<double> CheckpointReader::reals(std::size_t expected, std::string_view what) {
  std::vector<double> v = reals();
  if (v.size() != expected) {
    fail(fmt::format("the checkpoint holds {} values of {} where this case needs {}", v.size(), what, expected));
  }
  return v;
}
Vector CheckpointReader::vector() {
  Vector v(static_cast<Eigen::Index>(count()));
  raw(v.data(), static_cast<std::size_t>(v.size()) * sizeof(double));
  return v;
}
Vector CheckpointReader::vector(Eigen::Index expected, std::string_view what) {
  Vector v = vector();
  if (v.size() != expected) {
    fail(fmt::format("the checkpoint holds {} values of {} where this case needs {}", v.size(), what, expected));
  }
  return v;
}
Vector2 CheckpointReader::vector2() {
  const double x = real();
  return {x, real()};
}
Vector3 CheckpointReader::vector3() {
  Vector3 v;
  for (int k = 0; k < 3; ++k) v[k] = real();
  return v;
}
std::vector<Vector3> CheckpointReader::vectors(std::size_t expected, std::string_view what) {
  std::vector<Vector3> v(count());
  if (v.size() != expected) {
    fail(fmt::format("the checkpoint holds {} vectors of {} where this case needs {}", v.size(), what, expected));
  }
  for (Vector3& x : v) x = vector3();
  return v;
}
std::vector<Vector2> CheckpointReader::vectors2() {
  std::vector<Vector2> v(count());
  for (Vector2& x : v) x = vector2();
  return v;
}
std::string CheckpointReader::text() {
  std::string s(count(), '\0');
  raw(s.data(), s.size());
  return s;
}
void CheckpointReader::read_tag(std::string_view name) {
  const std::string found = text();
  if (found != name)
    fail(fmt::format("the checkpoint has '{}' where '{}' belongs (corrupt or another kind)", found, name));
}

}  // namespace bfsi::io
