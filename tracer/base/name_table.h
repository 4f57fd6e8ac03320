#pragma once
// One table of names per choice (yocto-gl's *_names): the CLI's checks and
// help, the viewer's combos, the bench and the stats JSON all read the same
// rows, so each name is spelled once and a new choice is one new row.
//
// A small enum's table is a span of NamedValue. The larger choices
// (AccelKind, SchedulerKind, StagePreset in render/stage_table.h) have rows
// of their own with the same name and summary fields, so the helpers below
// serve every table.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tracer {

template <class Value>
struct NamedValue {
  Value value;
  const char* name;     // what the user types and reads: flags, panel, JSON
  const char* summary;  // one line for help text and tooltips
};

// The row called name; nullptr when there is none.
template <class Row>
const Row* find_by_name(std::span<const Row> rows, std::string_view name) {
  for (const Row& row : rows)
    if (name == row.name) return &row;
  return nullptr;
}

// The name of value's row. Every value has one (the settings tests check),
// so "?" only shows a table missing a row.
template <class Value>
const char* name_of(std::span<const NamedValue<Value>> rows, Value value) {
  for (const NamedValue<Value>& row : rows)
    if (row.value == value) return row.name;
  return "?";
}

// Every name, in table order (what CLI::IsMember takes).
template <class Row>
std::vector<std::string> names_of(std::span<const Row> rows) {
  std::vector<std::string> names;
  for (const Row& row : rows) names.emplace_back(row.name);
  return names;
}

// "a, b, c": for error messages and help text.
template <class Row>
std::string joined_names(std::span<const Row> rows) {
  std::string names;
  for (const Row& row : rows) names += (names.empty() ? "" : ", ") + std::string(row.name);
  return names;
}

}  // namespace tracer
