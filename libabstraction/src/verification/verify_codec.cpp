// The byte form of a task's results and counterexamples (see verify_codec.h): their fields in
// declaration order, an optional one as a presence flag and then its value.

#include "verification/verify_codec.h"

namespace abstraction {

namespace {
void put_optional(des::ByteWriter& writer, const std::optional<std::uint64_t>& value) {
  writer.put_bool(value.has_value());
  if (value) writer.put_u64(*value);
}

std::optional<std::uint64_t> read_optional(des::ByteReader& reader) {
  if (!reader.boolean()) return std::nullopt;
  return reader.u64();
}
}  // namespace

void put_counterexample(des::ByteWriter& writer, const Counterexample& example) {
  writer.put_u64(static_cast<std::uint64_t>(example.check));
  writer.put_u64(example.region);
  writer.put_u64(static_cast<std::uint64_t>(example.label));
  writer.put_u64(example.index);
  writer.put_f64(example.initial.x());
  writer.put_f64(example.initial.y());
  writer.put_u64(example.trace.size());
  for (const std::string& event : example.trace) writer.put_text(event);
  writer.put_text(example.reason);
  writer.put_bool(example.wind.has_value());
  if (example.wind) {
    writer.put_f64(example.wind->x());
    writer.put_f64(example.wind->y());
  }
  writer.put_u64(example.wind_direction);
  put_optional(writer, example.realisation_seed);
  put_optional(writer, example.noise_seed);
}

Counterexample read_counterexample(des::ByteReader& reader) {
  Counterexample example;
  example.check = static_cast<Check>(reader.unsigned_as<std::uint8_t>());
  example.region = reader.unsigned_as<RegionId>();
  example.label = static_cast<Label>(reader.unsigned_as<std::uint8_t>());
  example.index = reader.u64();
  const double x = reader.f64();
  example.initial = Vec2(x, reader.f64());
  const std::size_t events = reader.unsigned_as<std::size_t>();
  for (std::size_t k = 0; k < events; ++k) example.trace.push_back(reader.text());
  example.reason = reader.text();
  if (reader.boolean()) {
    const double wx = reader.f64();
    example.wind = Vec2(wx, reader.f64());
  }
  example.wind_direction = reader.unsigned_as<std::size_t>();
  example.realisation_seed = read_optional(reader);
  example.noise_seed = read_optional(reader);
  return example;
}

// Every field of TaskResult, in order: one added there must be added here.
void put_task(des::ByteWriter& writer, const TaskResult& task) {
  writer.put_u64(task.trajectories);
  writer.put_f64(task.largest_exit_time);
  writer.put_f64(task.largest_ratio);
  writer.put_u64(task.destinations.size());
  for (std::int64_t destination : task.destinations) writer.put_i64(destination);
  writer.put_u64(task.violations);
  writer.put_u64(task.examples.size());
  for (const Counterexample& example : task.examples) put_counterexample(writer, example);
  writer.put_bool(task.ran);
  for (double value : {task.largest_step, task.largest_step_ratio, task.reach, task.reach_bound})
    writer.put_f64(value);
}

TaskResult read_task(des::ByteReader& reader) {
  TaskResult task;
  task.trajectories = reader.unsigned_as<std::size_t>();
  task.largest_exit_time = reader.f64();
  task.largest_ratio = reader.f64();
  const std::size_t destinations = reader.unsigned_as<std::size_t>();
  for (std::size_t k = 0; k < destinations; ++k) task.destinations.push_back(reader.i64());
  task.violations = reader.unsigned_as<std::size_t>();
  const std::size_t examples = reader.unsigned_as<std::size_t>();
  for (std::size_t k = 0; k < examples; ++k) task.examples.push_back(read_counterexample(reader));
  task.ran = reader.boolean();
  for (double* value :
       {&task.largest_step, &task.largest_step_ratio, &task.reach, &task.reach_bound})
    *value = reader.f64();
  return task;
}

}  // namespace abstraction
