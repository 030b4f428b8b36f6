// Strict reading of TOML case files, shared by both stages.
//
// Every accessor records the key it read; CaseFile::finish() then rejects any
// key nobody read (a misspelt option is an error, never silently ignored).
// Every error is an InputError "FILE: section.key: expected ..., got ...".
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace hycoast {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  // true: value must be > min
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false}; }
  bool contains(double v) const { return (min_exclusive ? v > min : v >= min) && v <= max; }
  std::string describe() const;
};

class CaseFile;

// A view of one table of the case file ("" for the root).
class CaseTable {
 public:
  // Full dotted path of a key in this table, for messages.
  std::string path(const std::string& key) const;
  bool has(const std::string& key) const;

  double number(const std::string& key, double fallback, Range range = {}) const;
  double required_number(const std::string& key, Range range = {}) const;
  std::optional<double> optional_number(const std::string& key, Range range = {}) const;
  long integer(const std::string& key, long fallback, long min, long max) const;
  long required_integer(const std::string& key, long min, long max) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::string required_string(const std::string& key) const;
  // One of `choices`; the message lists them.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) const;
  std::vector<double> numbers(const std::string& key, Range range = {}) const;  // [] if absent
  std::vector<std::string> strings(const std::string& key) const;              // [] if absent
  // [[x, z], [x, z], ...] pairs; [] if absent.
  std::vector<std::array<double, 2>> pairs(const std::string& key) const;

  std::optional<CaseTable> optional_table(const std::string& key) const;
  CaseTable table(const std::string& key) const;  // required
  // An array of tables ([[gauge]] ...); [] if absent.
  std::vector<CaseTable> tables(const std::string& key) const;

  // Throws InputError naming `key` with `expected` (for checks that span keys).
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

  const std::string& file_name() const;

 private:
  friend class CaseFile;
  CaseTable(const CaseFile* file, const toml::table* table, std::string prefix)
      : file_(file), table_(table), prefix_(std::move(prefix)) {}
  const toml::node* lookup(const std::string& key) const;
  const CaseFile* file_;
  const toml::table* table_;
  std::string prefix_;
};

class CaseFile {
 public:
  // Parses `path`; a syntax error is an InputError with the line and column.
  static std::unique_ptr<CaseFile> load(const std::string& path);
  static std::unique_ptr<CaseFile> from_string(const std::string& text,
                                               const std::string& name);

  CaseTable root() const { return CaseTable(this, &table_, ""); }
  // Rejects every key that no accessor read ("unknown key 'physics.frction'").
  void finish() const;

  const std::string& file_name() const { return name_; }
  const std::string& text() const { return text_; }  // the full source, for provenance
  // Directory of the case file, to resolve relative paths inside it.
  std::string directory() const;
  // `relative` resolved against directory() (absolute paths unchanged).
  std::string resolve(const std::string& relative) const;

 private:
  friend class CaseTable;
  CaseFile() = default;
  std::string name_, text_;
  toml::table table_;
  mutable std::set<std::string> used_;
};

}  // namespace hycoast
