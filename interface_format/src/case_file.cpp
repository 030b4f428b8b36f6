#include "hycoast/case_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "hycoast/input_error.hpp"

namespace hycoast {

namespace {

std::string node_text(const toml::node& node) {
  std::ostringstream out;
  node.visit([&out](const auto& value) { out << value; });
  return out.str();
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

std::optional<double> as_number(const toml::node& node) {
  if (auto v = node.as_floating_point()) return v->get();
  if (auto v = node.as_integer()) return static_cast<double>(v->get());
  return std::nullopt;
}

}  // namespace

std::string Range::describe() const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi) return std::string("a number in ") + (min_exclusive ? "(" : "[") +
                       format_number(min) + ", " + format_number(max) + "]";
  if (lo) return std::string("a number ") + (min_exclusive ? "> " : ">= ") + format_number(min);
  if (hi) return "a number <= " + format_number(max);
  return "a number";
}

// ---------------------------------------------------------------------------
std::unique_ptr<CaseFile> CaseFile::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(input_message(path, "", "cannot open the case file"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return from_string(buffer.str(), path);
}

std::unique_ptr<CaseFile> CaseFile::from_string(const std::string& text, const std::string& name) {
  std::unique_ptr<CaseFile> file(new CaseFile());
  file->name_ = name;
  file->text_ = text;
  try {
    file->table_ = toml::parse(file->text_, name);
  } catch (const toml::parse_error& e) {
    std::ostringstream out;
    out << name << ":" << e.source().begin.line << ":" << e.source().begin.column
        << ": TOML syntax error: " << e.description();
    throw InputError(out.str());
  }
  return file;
}

std::string CaseFile::directory() const {
  const auto slash = name_.find_last_of('/');
  return slash == std::string::npos ? "." : name_.substr(0, slash);
}

std::string CaseFile::resolve(const std::string& relative) const {
  if (!relative.empty() && relative[0] == '/') return relative;
  return directory() + "/" + relative;
}

namespace {
void collect_unknown(const toml::table& table, const std::string& prefix,
                     const std::set<std::string>& used, std::vector<std::string>& unknown) {
  for (const auto& [key, node] : table) {
    const std::string full = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (!used.count(full)) {
      unknown.push_back(full);
      continue;
    }
    if (const auto* sub = node.as_table()) collect_unknown(*sub, full, used, unknown);
    if (const auto* arr = node.as_array()) {
      for (std::size_t i = 0; i < arr->size(); ++i) {
        if (const auto* sub = (*arr)[i].as_table()) {
          collect_unknown(*sub, full + "[" + std::to_string(i) + "]", used, unknown);
        }
      }
    }
  }
}
}  // namespace

void CaseFile::finish() const {
  std::vector<std::string> unknown;
  collect_unknown(table_, "", used_, unknown);
  if (unknown.empty()) return;
  std::string list;
  for (const auto& k : unknown) list += (list.empty() ? "'" : ", '") + k + "'";
  throw InputError(input_message(name_, unknown.front(),
                                 "unknown key (not an option of this program; check the "
                                 "spelling and the section): " + list));
}

// ---------------------------------------------------------------------------
const std::string& CaseTable::file_name() const { return file_->file_name(); }

std::string CaseTable::path(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

bool CaseTable::has(const std::string& key) const { return table_->contains(key); }

void CaseTable::fail(const std::string& key, const std::string& expected) const {
  throw InputError(input_message(file_->file_name(), path(key), expected));
}

const toml::node* CaseTable::lookup(const std::string& key) const {
  const toml::node* node = table_->get(key);
  if (node) file_->used_.insert(path(key));
  return node;
}

std::optional<double> CaseTable::optional_number(const std::string& key, Range range) const {
  const toml::node* node = lookup(key);
  if (!node) return std::nullopt;
  const auto v = as_number(*node);
  if (!v) fail(key, "expected " + range.describe() + ", got " + type_name(*node) + " " + node_text(*node));
  if (!std::isfinite(*v) || !range.contains(*v)) {
    fail(key, "expected " + range.describe() + ", got " + format_number(*v));
  }
  return v;
}

double CaseTable::number(const std::string& key, double fallback, Range range) const {
  return optional_number(key, range).value_or(fallback);
}

double CaseTable::required_number(const std::string& key, Range range) const {
  const auto v = optional_number(key, range);
  if (!v) fail(key, "missing: expected " + range.describe());
  return *v;
}

long CaseTable::integer(const std::string& key, long fallback, long min, long max) const {
  const toml::node* node = lookup(key);
  if (!node) return fallback;
  const auto* v = node->as_integer();
  const std::string expected = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!v) fail(key, "expected " + expected + ", got " + type_name(*node) + " " + node_text(*node));
  if (v->get() < min || v->get() > max) fail(key, "expected " + expected + ", got " + std::to_string(v->get()));
  return static_cast<long>(v->get());
}

long CaseTable::required_integer(const std::string& key, long min, long max) const {
  if (!has(key)) {
    fail(key, "missing: expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return integer(key, 0, min, max);
}

bool CaseTable::boolean(const std::string& key, bool fallback) const {
  const toml::node* node = lookup(key);
  if (!node) return fallback;
  const auto* v = node->as_boolean();
  if (!v) fail(key, "expected true or false, got " + type_name(*node) + " " + node_text(*node));
  return v->get();
}

std::string CaseTable::string(const std::string& key, const std::string& fallback) const {
  const toml::node* node = lookup(key);
  if (!node) return fallback;
  const auto* v = node->as_string();
  if (!v) fail(key, "expected a string, got " + type_name(*node) + " " + node_text(*node));
  return v->get();
}

std::string CaseTable::required_string(const std::string& key) const {
  if (!has(key)) fail(key, "missing: expected a string");
  return string(key, "");
}

std::string CaseTable::choice(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& choices) const {
  const std::string value = string(key, fallback);
  for (const auto& c : choices) {
    if (c == value) return value;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
  fail(key, "expected one of " + list + ", got \"" + value + "\"");
}

std::vector<double> CaseTable::numbers(const std::string& key, Range range) const {
  const toml::node* node = lookup(key);
  if (!node) return {};
  const auto* arr = node->as_array();
  if (!arr) fail(key, "expected an array of numbers, got " + type_name(*node));
  std::vector<double> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto v = as_number((*arr)[i]);
    const std::string where = key + "[" + std::to_string(i) + "]";
    if (!v) fail(where, "expected " + range.describe() + ", got " + type_name((*arr)[i]));
    if (!std::isfinite(*v) || !range.contains(*v)) {
      fail(where, "expected " + range.describe() + ", got " + format_number(*v));
    }
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> CaseTable::strings(const std::string& key) const {
  const toml::node* node = lookup(key);
  if (!node) return {};
  const auto* arr = node->as_array();
  if (!arr) fail(key, "expected an array of strings, got " + type_name(*node));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto* s = (*arr)[i].as_string();
    if (!s) fail(key + "[" + std::to_string(i) + "]", "expected a string, got " + type_name((*arr)[i]));
    out.push_back(s->get());
  }
  return out;
}

std::vector<std::array<double, 2>> CaseTable::pairs(const std::string& key) const {
  const toml::node* node = lookup(key);
  if (!node) return {};
  const auto* arr = node->as_array();
  if (!arr) fail(key, "expected an array of [x, z] pairs, got " + type_name(*node));
  std::vector<std::array<double, 2>> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto* pair = (*arr)[i].as_array();
    const std::string where = key + "[" + std::to_string(i) + "]";
    if (!pair || pair->size() != 2) fail(where, "expected a pair [x, z] of two numbers");
    const auto a = as_number((*pair)[0]);
    const auto b = as_number((*pair)[1]);
    if (!a || !b || !std::isfinite(*a) || !std::isfinite(*b)) {
      fail(where, "expected a pair [x, z] of two finite numbers");
    }
    out.push_back({*a, *b});
  }
  return out;
}

std::optional<CaseTable> CaseTable::optional_table(const std::string& key) const {
  const toml::node* node = lookup(key);
  if (!node) return std::nullopt;
  const auto* sub = node->as_table();
  if (!sub) fail(key, "expected a table [" + path(key) + "], got " + type_name(*node));
  return CaseTable(file_, sub, path(key));
}

CaseTable CaseTable::table(const std::string& key) const {
  auto t = optional_table(key);
  if (!t) fail(key, "missing: expected a table [" + path(key) + "]");
  return *t;
}

std::vector<CaseTable> CaseTable::tables(const std::string& key) const {
  const toml::node* node = lookup(key);
  if (!node) return {};
  const auto* arr = node->as_array();
  if (!arr) fail(key, "expected an array of tables [[" + path(key) + "]], got " + type_name(*node));
  std::vector<CaseTable> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto* sub = (*arr)[i].as_table();
    const std::string element = path(key) + "[" + std::to_string(i) + "]";
    if (!sub) fail(key + "[" + std::to_string(i) + "]", "expected a table");
    file_->used_.insert(element);
    out.push_back(CaseTable(file_, sub, element));
  }
  return out;
}

}  // namespace hycoast
