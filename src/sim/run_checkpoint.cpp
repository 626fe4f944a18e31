// Checkpoints of `bfsi run`: when they are written, what their header records, and the restart checks.
#include "sim/run_checkpoint.hpp"

#include <fmt/format.h>

#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "sim/scenario.hpp"

namespace bfsi::sim {
namespace {

// Format 2: a re-meshed finite-volume run saves its mesh, the geometry frames their series.
constexpr const char* kMagic = "bfsi-run-ckpt-2";
constexpr const char* kWhat = "a bfsi run checkpoint";

bool restart_may_change(const std::string& key) {
  return key.ends_with(".end_time") || key.starts_with("simulation.checkpoint.");
}

void flatten(const io::Case& config, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [key, value] : config.values()) {
    if (!restart_may_change(prefix + key)) out[prefix + key] = io::format_value(value);
  }
  for (const auto& [key, tables] : config.table_arrays()) {
    out[prefix + key + ".count"] = std::to_string(tables.size());
    for (std::size_t i = 0; i < tables.size(); ++i) flatten(tables[i], fmt::format("{}{}[{}].", prefix, key, i), out);
  }
}

std::map<std::string, std::string> parse_fingerprint(const std::string& text) {
  std::map<std::string, std::string> keys;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto equals = line.find(" = ");
    if (equals != std::string::npos) keys[line.substr(0, equals)] = line.substr(equals + 3);
  }
  return keys;
}

/// The spec of a flattened key ("coupling.convergence[0].measure"), null if the schema has none.
const io::KeySpec* spec_of(const io::Schema& schema, const std::string& key) {
  const auto open = key.find('[');
  if (open == std::string::npos) return schema.find(key);
  const io::KeySpec* table = schema.find(key.substr(0, open));
  const auto close = key.find("].", open);
  if (table == nullptr || table->element == nullptr || close == std::string::npos) return nullptr;
  return spec_of(*table->element, key.substr(close + 2));
}

/// A checkpoint written before an enumerated value was renamed records its old spelling
/// ("implicit-serial"): it stands for the new one (implicit_serial), as it would when read from a file.
void to_current_spellings(const io::Schema& schema, std::map<std::string, std::string>& keys) {
  for (auto& [key, value] : keys) {
    const io::KeySpec* spec = spec_of(schema, key);
    if (spec == nullptr || spec->choices.empty() || value.size() < 2 || value.front() != '"') continue;
    const std::string* name = spec->choices.resolve(value.substr(1, value.size() - 2));
    if (name != nullptr) value = "\"" + *name + "\"";
  }
}

/// The first difference between the case of a checkpoint and this one, "" if none.
std::string case_difference(const std::string& checkpoint, const io::Case& config) {
  auto written = parse_fingerprint(checkpoint);
  to_current_spellings(config.schema(), written);
  const auto& there = written;
  const auto here = parse_fingerprint(case_fingerprint(config));
  // Another scenario first: it differs in many keys, and that one says it all.
  const auto scenario_there = there.find("case.scenario"), scenario_here = here.find("case.scenario");
  if (scenario_there != there.end() && scenario_here != here.end() && scenario_there->second != scenario_here->second) {
    return fmt::format("case.scenario = {} in the checkpoint, {} in this case", scenario_there->second,
                       scenario_here->second);
  }
  for (const auto& [key, value] : here) {
    const auto it = there.find(key);
    if (it == there.end()) return fmt::format("{} = {} is not a key of the checkpoint's case", key, value);
    if (it->second != value) return fmt::format("{} = {} in the checkpoint, {} in this case", key, it->second, value);
  }
  for (const auto& [key, value] : there) {
    if (here.count(key) == 0) return fmt::format("the checkpoint's case has {} = {}, this one not", key, value);
  }
  return "";
}

struct Header {
  std::string fingerprint;
  std::string refusal;
  long step = 0;
  double time = 0.0;
  std::vector<std::pair<std::string, std::uintmax_t>> outputs;
};

Header read_header(io::CheckpointReader& in) {
  Header h;
  in.read_tag("case");
  h.fingerprint = in.text();
  h.refusal = in.text();
  h.step = static_cast<long>(in.integer());
  h.time = in.real();
  const std::int64_t n = in.integer();
  if (n < 0 || n > 1000) in.fail("the checkpoint is corrupt (its list of outputs)");
  for (std::int64_t i = 0; i < n; ++i) {
    std::string name = in.text();
    const std::int64_t size = in.integer();
    if (size < 0) in.fail("the checkpoint is corrupt (an output's size)");
    h.outputs.emplace_back(std::move(name), static_cast<std::uintmax_t>(size));
  }
  return h;
}

const char* kOnlyEndTime =
    "only simulation.end_time (vacuum.end_time) and simulation.checkpoint.* may change on a restart";

}  // namespace

void declare_checkpoint_schema(io::Schema& schema) {
  schema.section("simulation.checkpoint",
                 "Checkpoints of `bfsi run` (checkpoint.bin in the run folder, for `bfsi run CASE --restart DIR`): "
                 "always at the end of a run and at an interruption (SIGINT, SIGTERM), and periodically by these "
                 "keys; a checkpoint replaces the previous one atomically.");
  schema.add_integer("simulation.checkpoint.every_steps", 0)
      .range(0, 1e9)
      .doc("Write a checkpoint every this many time steps; 0: not by step count");
  schema.add_real("simulation.checkpoint.every_seconds", 600.0)
      .non_negative()
      .unit("s")
      .doc(
          "Write a checkpoint once this much wall time has passed since the last one (checked after each step); 0: "
          "not by wall time");
}

void RunState::save(io::CheckpointWriter& out) const {
  out.tag("responses");
  out.integer(static_cast<std::int64_t>(items_.size()));
  for (const Item& item : items_) {
    if (const auto* d = std::get_if<double*>(&item)) out.real(**d);
    if (const auto* l = std::get_if<long*>(&item)) out.integer(**l);
    if (const auto* v = std::get_if<std::vector<double>*>(&item)) out.reals(**v);
  }
}

void RunState::load(io::CheckpointReader& in) {
  in.read_tag("responses");
  if (in.integer() != static_cast<std::int64_t>(items_.size())) in.fail("the checkpoint's running responses differ");
  for (const Item& item : items_) {
    if (auto* d = std::get_if<double*>(&item)) **d = in.real();
    if (auto* l = std::get_if<long*>(&item)) **l = static_cast<long>(in.integer());
    if (auto* v = std::get_if<std::vector<double>*>(&item)) **v = in.reals();
  }
}

std::string case_fingerprint(const io::Case& config) {
  std::map<std::string, std::string> keys;
  flatten(config, "", keys);
  std::string text;
  for (const auto& [key, value] : keys) text += key + " = " + value + "\n";
  return text;
}

std::string checkpoint_mismatch(const io::Case& config, const std::filesystem::path& file) {
  try {
    io::CheckpointReader in(file, kMagic, kWhat);
    const Header h = read_header(in);
    return case_difference(h.fingerprint, config);
  } catch (const core::InputError& e) {
    return e.what();
  }
}

std::string restart_refusal(const io::Case& config, const std::filesystem::path& folder) {
  const Scenario& scenario = find_scenario(config.string("case.scenario"));
  if (scenario.steps_section.empty()) {
    return fmt::format("scenario {} writes no checkpoints: it cannot be continued (run it again)", scenario.name);
  }
  const std::filesystem::path file = folder / kRunCheckpoint;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    return fmt::format(
        "{}: no checkpoint there (bfsi run writes one at the end of a run, at an interruption and "
        "by simulation.checkpoint.every_steps / every_seconds)",
        file.string());
  }
  try {
    io::CheckpointReader in(file, kMagic, kWhat);
    const Header h = read_header(in);
    if (const std::string d = case_difference(h.fingerprint, config); !d.empty()) {
      return fmt::format("{}: written for another case: {}; {}", file.string(), d, kOnlyEndTime);
    }
    if (!h.refusal.empty()) return fmt::format("{}: {}", file.string(), h.refusal);
    const std::string& section = scenario.steps_section;
    const long n_steps = step_count(config, section + ".end_time", section + ".time_step");
    if (h.step >= n_steps) {
      return fmt::format(
          "{}: the checkpoint is at step {} (t = {} s) of {} steps: nothing to continue; raise {}.end_time (--set "
          "{}.end_time=T)",
          file.string(), h.step, core::format_number(h.time), n_steps, section, section);
    }
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

RunCheckpoints::RunCheckpoints(const io::Case& config, const io::RunFolder& folder, std::vector<std::string> outputs)
    : config_(config),
      file_(folder.file(kRunCheckpoint)),
      root_(folder.root()),
      outputs_(std::move(outputs)),
      restart_(folder.resumed()),
      every_steps_(static_cast<long>(config.integer("simulation.checkpoint.every_steps"))),
      every_seconds_(config.real("simulation.checkpoint.every_seconds")),
      last_time_(std::chrono::steady_clock::now()) {}

long RunCheckpoints::restore(long n_steps, const Load& load) {
  io::CheckpointReader in(file_, kMagic, kWhat);
  const Header h = read_header(in);
  if (const std::string difference = case_difference(h.fingerprint, config_); !difference.empty()) {
    in.fail(fmt::format("written for another case: {}; {}", difference, kOnlyEndTime));
  }
  if (!h.refusal.empty()) in.fail(h.refusal);
  if (h.step >= n_steps) {
    in.fail(fmt::format("the checkpoint is at step {} (t = {} s) of {} steps: nothing to continue; raise end_time",
                        h.step, core::format_number(h.time), n_steps));
  }
  in.read_tag("state");
  load(in);
  in.read_tag("end");
  // The outputs as they were at the checkpoint: rows written after it (a run killed later) go.
  for (const auto& [name, size] : h.outputs) {
    const std::filesystem::path path = root_ / name;
    std::error_code ec;
    const std::uintmax_t now = std::filesystem::exists(path, ec) ? std::filesystem::file_size(path, ec) : 0;
    if (now < size) {
      in.fail(fmt::format("{} holds {} bytes, fewer than the {} it had at the checkpoint: the run folder was changed",
                          name, now, size));
    }
    if (now > size) std::filesystem::resize_file(path, size);
  }
  last_step_ = h.step;
  core::logger("run")->info("continuing from {} at step {}, t = {} s", file_.string(), h.step,
                            core::format_number(h.time));
  return h.step;
}

void RunCheckpoints::after_step(long step, double time, bool always, const Save& save) {
  const bool by_steps = every_steps_ > 0 && step % every_steps_ == 0;
  const bool by_time =
      every_seconds_ > 0.0 &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_time_).count() >= every_seconds_;
  if (always || by_steps || by_time) write(step, time, save);
}

void RunCheckpoints::write(long step, double time, const Save& save) {
  if (step == last_step_) return;  // this state is the checkpoint already
  const auto start = std::chrono::steady_clock::now();
  io::CheckpointWriter out(file_, kMagic);
  out.tag("case");
  out.text(case_fingerprint(config_));
  out.text(refusal_ ? refusal_() : std::string());
  out.integer(step);
  out.real(time);
  out.integer(static_cast<std::int64_t>(outputs_.size()));
  for (const std::string& name : outputs_) {
    std::error_code ec;
    const std::filesystem::path path = root_ / name;
    out.text(name);
    out.integer(std::filesystem::exists(path, ec) ? static_cast<std::int64_t>(std::filesystem::file_size(path, ec))
                                                  : 0);
  }
  out.tag("state");
  save(out);
  out.tag("end");
  const std::uintmax_t bytes = out.commit();
  last_step_ = step;
  last_time_ = std::chrono::steady_clock::now();
  core::logger("run")->debug("{} at step {}: {} bytes in {:.4f} s", file_.string(), step, bytes,
                             std::chrono::duration<double>(last_time_ - start).count());
}

}  // namespace bfsi::sim
