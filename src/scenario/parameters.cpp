// SPDX-License-Identifier: GPL-3.0-or-later
/// Scenario schema, TOML loading with overrides, validation with "did you mean", typed getters.
#include "scenario/parameters.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/error.hpp"
#include "scenario/parameters_text.hpp"

namespace brisance::scenario {
// The text and validation helpers live in parameters_text.cpp, split out for size.
using namespace detail;

// ---------------------------------------------------------------------------------------- schema

void ParameterSchema::declare(ParameterDeclaration declaration) {
  if (declaration.path.empty() || find(declaration.path) != nullptr) {
    throw std::logic_error(fmt::format("parameter '{}' declared twice or empty", declaration.path));
  }
  if (declaration.default_value && !default_node(declaration)) {
    throw std::logic_error(
        fmt::format("default \"{}\" of parameter '{}' does not fit its kind", *declaration.default_value, declaration.path));
  }
  declarations_.push_back(std::move(declaration));
}

const ParameterDeclaration* ParameterSchema::find(std::string_view generic_path) const {
  const auto found = std::find_if(declarations_.begin(), declarations_.end(),
                                  [&](const ParameterDeclaration& d) { return d.path == generic_path; });
  return found == declarations_.end() ? nullptr : &*found;
}

void ParameterSchema::print_reference(std::ostream& out) const {
  const auto unit_of = [](const ParameterDeclaration& d) {
    const bool numeric = d.kind == ValueKind::number || d.kind == ValueKind::number_array || d.kind == ValueKind::point_array;
    return numeric ? std::string(si_unit(d.dimension)) : std::string();
  };
  const auto default_of = [](const ParameterDeclaration& d) {
    return d.default_value ? (d.default_value->empty() ? std::string("\"\"") : *d.default_value) : std::string("-");
  };
  const auto section_of = [](const std::string& path) {
    const auto dot = path.find('.');
    return dot == std::string::npos ? std::string() : path.substr(0, dot);
  };
  std::size_t path_width = 4;
  std::size_t unit_width = 4;
  std::size_t default_width = 7;
  std::vector<std::string> sections;
  for (const auto& d : declarations_) {
    path_width = std::max(path_width, d.path.size());
    unit_width = std::max(unit_width, unit_of(d).size());
    default_width = std::max(default_width, default_of(d).size());
    if (std::find(sections.begin(), sections.end(), section_of(d.path)) == sections.end()) {
      sections.push_back(section_of(d.path));
    }
  }
  out << "Brisance scenario parameters (TOML).\n"
         "Numbers are SI (m, s, Pa, kg/m^3, m/s, J/m^2, 1/s); a string may carry a unit instead, such as\n"
         "\"18 GPa\", \"100 mm\", \"25 us\", \"2.6 g/cm3\". Angles written as plain numbers are degrees\n"
         "(friction_angle = 40). 'hole[].x' is a key of every [[hole]] table, 'explosive.*.density' a key of\n"
         "every [explosive.NAME] table. A default of '-' means none: the key is required where it is used.\n";
  for (const auto& section : sections) {
    if (section.empty()) {
      out << "\n(top level)\n";
    } else if (section.ends_with("[]")) {
      out << fmt::format("\n[[{}]]\n", section.substr(0, section.size() - 2));
    } else if (is_table(*this, section + ".*") && child_names(*this, section).empty()) {
      out << fmt::format("\n[{}.NAME]\n", section);
    } else {
      out << fmt::format("\n[{}]\n", section);
    }
    out << fmt::format("  {:<{}}  {:<8}  {:<{}}  {:<{}}  {}\n", "path", path_width, "type", "unit", unit_width, "default",
                       default_width, "meaning");
    for (const auto& d : declarations_) {
      if (section_of(d.path) != section) {
        continue;
      }
      std::string doc = d.doc;
      if (d.dimension == Dimension::angle && d.kind != ValueKind::string) {
        doc += " [plain numbers are degrees]";
      }
      if (!d.choices.empty()) {
        doc += " (one of: " + comma_list(d.choices) + ")";
      }
      out << fmt::format("  {:<{}}  {:<8}  {:<{}}  {:<{}}  {}\n", d.path, path_width, kind_name(d.kind), unit_of(d), unit_width,
                         default_of(d), default_width, doc);
    }
  }
}

// ---------------------------------------------------------------------------------------- section

namespace {

/// The declaration of "generic.key" with the expected kind; std::logic_error otherwise.
const ParameterDeclaration& declared(const ParameterSchema& schema, const std::string& generic, std::string_view key,
                                     std::optional<ValueKind> kind) {
  const ParameterDeclaration* declaration = schema.find(join(generic, key));
  if (declaration == nullptr) {
    throw std::logic_error(fmt::format("parameter '{}' is not declared", join(generic, key)));
  }
  if (kind && declaration->kind != *kind) {
    throw std::logic_error(fmt::format("parameter '{}' is read with the getter of another kind", declaration->path));
  }
  return *declaration;
}

}  // namespace

bool Section::has(std::string_view key) const {
  declared(document_->schema(), generic_path_, key, std::nullopt);
  return table_ != nullptr && table_->contains(key);
}

std::pair<const toml::node*, const ParameterDeclaration*> Section::lookup(std::string_view key, ValueKind kind,
                                                                          toml::table& holder) const {
  const ParameterDeclaration& declaration = declared(document_->schema(), generic_path_, key, kind);
  const toml::node* node = table_ != nullptr ? table_->get(key) : nullptr;
  if (node == nullptr && declaration.default_value) {
    holder = *default_node(declaration);
    node = holder.get("v");
  }
  if (const std::string why = node != nullptr ? check_value(*node, declaration) : ""; !why.empty()) {
    fail(key, fmt::format("'{}': {}", join(path_, key), why));
  }
  return {node, &declaration};
}

void Section::missing(std::string_view key) const {
  const auto& declaration = declared(document_->schema(), generic_path_, key, std::nullopt);
  fail(key, fmt::format("missing key '{}' {}: {}", join(path_, key), kind_note(declaration), declaration.doc));
}

std::optional<double> Section::optional_number(std::string_view key) const {
  toml::table holder;
  const auto [node, declaration] = lookup(key, ValueKind::number, holder);
  std::string why;
  return node != nullptr ? to_si(*node, declaration->dimension, why) : std::nullopt;
}

double Section::number(std::string_view key) const {
  const auto value = optional_number(key);
  return value ? *value : (missing(key), 0.0);
}

double Section::positive(std::string_view key) const {
  const double value = number(key);
  if (!(value > 0.0)) {
    fail(key, fmt::format("'{}' must be positive (got {})", key, value));
  }
  return value;
}

std::int64_t Section::integer(std::string_view key) const {
  toml::table holder;
  const toml::node* node = lookup(key, ValueKind::integer, holder).first;
  return node != nullptr ? node->as_integer()->get() : (missing(key), 0);
}

std::optional<std::string> Section::optional_string(std::string_view key) const {
  toml::table holder;
  const toml::node* node = lookup(key, ValueKind::string, holder).first;
  return node != nullptr ? std::optional(node->as_string()->get()) : std::nullopt;
}

std::string Section::string(std::string_view key) const {
  auto value = optional_string(key);
  return value ? std::move(*value) : (missing(key), std::string());
}

bool Section::boolean(std::string_view key) const {
  toml::table holder;
  const toml::node* node = lookup(key, ValueKind::boolean, holder).first;
  return node != nullptr ? node->as_boolean()->get() : (missing(key), false);
}

std::vector<double> Section::numbers(std::string_view key) const {
  toml::table holder;
  const auto [node, declaration] = lookup(key, ValueKind::number_array, holder);
  if (node == nullptr) {
    missing(key);
  }
  std::vector<double> values;
  std::string why;
  if (node->as_array() == nullptr) return {*to_si(*node, declaration->dimension, why)};
  for (const auto& entry : *node->as_array()) {
    values.push_back(*to_si(entry, declaration->dimension, why));
  }
  return values;
}

std::vector<std::array<double, 2>> Section::points(std::string_view key) const {
  toml::table holder;
  const auto [node, declaration] = lookup(key, ValueKind::point_array, holder);
  if (node == nullptr) {
    missing(key);
  }
  std::vector<std::array<double, 2>> values;
  std::string why;
  for (const auto& entry : *node->as_array()) {
    const toml::array& pair = *entry.as_array();
    values.push_back({*to_si(*pair.get(0), declaration->dimension, why), *to_si(*pair.get(1), declaration->dimension, why)});
  }
  return values;
}

std::vector<std::string> Section::strings(std::string_view key) const {
  toml::table holder;
  const toml::node* node = lookup(key, ValueKind::string_array, holder).first;
  if (node == nullptr) {
    missing(key);
  }
  std::vector<std::string> values;
  for (const auto& entry : *node->as_array()) values.push_back(entry.as_string()->get());
  return values;
}

std::string Section::where(std::string_view key) const {
  const std::string key_path = join(path_, key);
  if (const std::string* text = document_->override_of(key_path); text != nullptr) {
    return fmt::format("{} (override '{}')", document_->file_name(), *text);
  }
  if (table_ == nullptr) {
    return document_->file_name();
  }
  if (const toml::node* node = table_->get(key); node != nullptr) {
    return fmt::format("{} ({})", document_->location(node, key_path), key_path);
  }
  return fmt::format("{} ({})", document_->location(table_, path_), path_);
}

void Section::fail(std::string_view key, const std::string& message) const {
  throw InputError(fmt::format("{}: {}", where(key), message));
}

// ---------------------------------------------------------------------------------------- document

struct ScenarioDocument::Problem {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::string message;
};

ScenarioDocument::ScenarioDocument() = default;
ScenarioDocument::ScenarioDocument(ScenarioDocument&&) noexcept = default;
ScenarioDocument& ScenarioDocument::operator=(ScenarioDocument&&) noexcept = default;
ScenarioDocument::~ScenarioDocument() = default;

ScenarioDocument ScenarioDocument::load(const std::filesystem::path& file, const ParameterSchema& schema,
                                        const std::vector<std::string>& overrides) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    throw InputError(fmt::format("{}: cannot open the scenario file", file.string()));
  }
  std::ostringstream text;
  text << stream.rdbuf();
  return parse(text.str(), file.string(), schema, overrides);
}

ScenarioDocument ScenarioDocument::parse(std::string_view text, std::string name, const ParameterSchema& schema,
                                         const std::vector<std::string>& overrides) {
  ScenarioDocument document;
  document.file_name_ = std::move(name);
  document.schema_ = &schema;
  try {
    document.root_ = std::make_unique<toml::table>(toml::parse(text, document.file_name_));
  } catch (const toml::parse_error& error) {
    throw InputError(fmt::format("{}:{}:{}: {}", document.file_name_, error.source().begin.line, error.source().begin.column,
                                 error.description()));
  }
  for (const auto& override_text : overrides) {
    document.apply_override(override_text);
  }
  document.validate();
  return document;
}

void ScenarioDocument::apply_override(const std::string& override_text) {
  const auto bad = [&](const std::string& why) {
    return InputError(fmt::format("{}: override '{}': {}", file_name_, override_text, why));
  };
  const std::size_t equals = override_text.find('=');
  const std::vector<std::string> parts = split_key_path(std::string_view(override_text).substr(0, equals));
  if (equals == std::string::npos || parts.empty()) {
    throw bad("expected key.path=value, such as rock.youngs_modulus=\"60 GPa\" or hole[0].delay=\"25 ms\"");
  }
  toml::table* table = root_.get();
  std::string path;
  std::string generic;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& part = parts[i];
    const std::string part_generic = child_generic(*schema_, generic, part);
    toml::node* node = table->get(part);
    if (is_table_array(*schema_, part_generic)) {
      toml::array* array = node != nullptr ? node->as_array() : nullptr;
      std::size_t index = 0;
      const std::string& digits = parts[++i];
      const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (array == nullptr || error != std::errc{} || end != digits.data() + digits.size() || index >= array->size() ||
          i + 1 >= parts.size() || !array->get(index)->is_table()) {
        throw bad(fmt::format("'{}' needs an index below the number of [[{}]] tables ({}) and a key, as in {}[0].x",
                              join(path, part), join(path, part), array != nullptr ? array->size() : 0, part));
      }
      table = array->get(index)->as_table();
      path = fmt::format("{}[{}]", join(path, part), index);
      generic = part_generic + "[]";
    } else if (is_table(*schema_, part_generic)) {
      if (node == nullptr) {
        table->insert(part, toml::table{});
        node = table->get(part);
      }
      if (!node->is_table()) {
        throw bad(fmt::format("'{}' is not a table in the file", join(path, part)));
      }
      table = node->as_table();
      path = join(path, part);
      generic = part_generic;
    } else {
      throw bad(unknown_message(*schema_, path, generic, part, true));
    }
  }
  const std::string& key = parts.back();
  const ParameterDeclaration* declaration = schema_->find(child_generic(*schema_, generic, key));
  if (declaration == nullptr && (is_table(*schema_, join(generic, key)) || is_table_array(*schema_, join(generic, key)))) {
    throw bad(fmt::format("'{}' is a table, not a value; override one of its keys", join(path, key)));
  }
  if (declaration == nullptr) {
    throw bad(unknown_message(*schema_, path, generic, key, false));
  }
  const std::string value_text(std::string_view(override_text).substr(equals + 1));
  const std::optional<toml::table> parsed = parse_toml_value(value_text);
  const toml::node* value = parsed ? parsed->get("v") : nullptr;
  if (value == nullptr || (declaration->kind == ValueKind::string && !value->is_string())) {
    const auto first = value_text.find_first_not_of(' ');
    table->insert_or_assign(key, first == std::string::npos ? std::string() : value_text.substr(first));
  } else {
    value->visit([&](const auto& typed) { table->insert_or_assign(key, typed); });  // a copy: no source position
  }
  const std::string key_path = join(path, key);
  std::erase_if(overrides_, [&](const auto& entry) { return entry.first == key_path; });
  overrides_.emplace_back(key_path, override_text);
}

void ScenarioDocument::validate() const {
  std::vector<Problem> problems;
  validate_table(*root_, "", "", problems);
  if (problems.empty()) {
    return;
  }
  std::stable_sort(problems.begin(), problems.end(),
                   [](const Problem& a, const Problem& b) { return std::pair(a.line, a.column) < std::pair(b.line, b.column); });
  std::string message;
  for (const auto& problem : problems) {
    message += (message.empty() ? "" : "\n") + problem.message;
  }
  throw InputError(message);
}

void ScenarioDocument::validate_table(const toml::table& table, const std::string& path, const std::string& generic_path,
                                      std::vector<Problem>& problems) const {
  for (const auto& [key, node] : table) {
    const std::string key_path = join(path, key.str());
    const std::string generic = child_generic(*schema_, generic_path, key.str());
    const auto report = [&](const std::string& text) {  // a problem of the value
      problems.push_back(
          {node.source().begin.line, node.source().begin.column, fmt::format("{}: {}", location(&node, key_path), text)});
    };
    const toml::array* array = node.as_array();
    if (const ParameterDeclaration* declaration = schema_->find(generic); declaration != nullptr) {
      if (const std::string why = check_value(node, *declaration); !why.empty()) {
        report(fmt::format("'{}': {}", key_path, why));
      }
    } else if (is_table_array(*schema_, generic)) {
      if (array == nullptr || !std::all_of(array->begin(), array->end(), [](auto& n) { return n.is_table(); })) {
        report(fmt::format("'{}' must be tables written as [[{}]]; got {}", key_path, key_path, describe(node)));
        continue;
      }
      for (std::size_t i = 0; i < array->size(); ++i) {
        validate_table(*array->get(i)->as_table(), fmt::format("{}[{}]", key_path, i), generic + "[]", problems);
      }
    } else if (is_table(*schema_, generic)) {
      if (!node.is_table()) {
        report(fmt::format("'{}' must be a table [{}]; got {}", key_path, key_path, describe(node)));
        continue;
      }
      validate_table(*node.as_table(), key_path, generic, problems);
    } else {
      const bool is_a_table = node.is_table() || (array != nullptr && array->is_array_of_tables());
      const auto& at = (key.source().begin.line != 0 ? key.source() : node.source()).begin;  // the key's position
      problems.push_back({at.line, at.column,
                          fmt::format("{}:{}:{}: {}", file_name_, at.line, at.column,
                                      unknown_message(*schema_, path, generic_path, key.str(), is_a_table))});
    }
  }
}

std::string ScenarioDocument::location(const toml::node* node, std::string_view path) const {
  if (const std::string* text = override_of(path); text != nullptr) {
    return fmt::format("{} (override '{}')", file_name_, *text);
  }
  if (node == nullptr || node->source().begin.line == 0) {
    return file_name_;
  }
  return fmt::format("{}:{}:{}", file_name_, node->source().begin.line, node->source().begin.column);
}

const std::string* ScenarioDocument::override_of(std::string_view path) const {
  for (const auto& [key_path, text] : overrides_) {
    if (key_path == path) {
      return &text;
    }
  }
  return nullptr;
}

Section ScenarioDocument::section(std::string_view name) const {
  const toml::table* table = root_.get();
  std::string generic;
  for (const auto& part : split_key_path(name)) {
    generic = child_generic(*schema_, generic, part);
    const toml::node* node = table != nullptr ? table->get(part) : nullptr;
    table = node != nullptr ? node->as_table() : nullptr;
  }
  if (!generic.empty() && !is_table(*schema_, generic)) {
    throw std::logic_error(fmt::format("'{}' is not a declared table", name));
  }
  return Section(this, std::string(name), generic, table);
}

bool ScenarioDocument::has_section(std::string_view name) const { return section(name).table_ != nullptr; }

std::vector<Section> ScenarioDocument::array(std::string_view name) const {
  if (!is_table_array(*schema_, name)) {
    throw std::logic_error(fmt::format("'{}' is not a declared array of tables", name));
  }
  std::vector<Section> entries;
  const toml::array* array = root_->get_as<toml::array>(name);
  for (std::size_t i = 0; array != nullptr && i < array->size(); ++i) {
    entries.push_back(Section(this, fmt::format("{}[{}]", name, i), fmt::format("{}[]", name), array->get(i)->as_table()));
  }
  return entries;
}

std::vector<std::pair<std::string, Section>> ScenarioDocument::named_tables(std::string_view name) const {
  const Section parent = section(name);
  if (!is_table(*schema_, join(parent.generic_path_, "*"))) {
    throw std::logic_error(fmt::format("'{}' does not declare named sub-tables", name));
  }
  std::vector<std::pair<std::string, Section>> tables;
  if (parent.table_ == nullptr) {
    return tables;
  }
  for (const auto& [key, node] : *parent.table_) {
    tables.emplace_back(std::string(key.str()),
                        Section(this, join(name, key.str()), join(parent.generic_path_, "*"), node.as_table()));
  }
  // toml::table is sorted by name: restore file order (tables made by overrides, without position, last).
  const auto position = [](const Section& s) {
    const auto& begin = s.table_->source().begin;
    return std::pair(begin.line == 0 ? UINT32_MAX : begin.line, begin.column);
  };
  std::stable_sort(tables.begin(), tables.end(),
                   [&](const auto& a, const auto& b) { return position(a.second) < position(b.second); });
  return tables;
}

std::string ScenarioDocument::to_toml() const {
  std::ostringstream out;
  out << toml::toml_formatter{*root_} << '\n';
  return out.str();
}

}  // namespace brisance::scenario
