// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Declared scenario parameters and validated access to a TOML scenario document.
///
/// Every scenario key is declared once (type, unit, default, doc) in a ParameterSchema; the
/// document is checked against it on load (unknown keys are errors with a "did you mean"), and
/// `brisance --list-parameters` prints the reference generated from the same declarations.
/// Generic paths: "rock.youngs_modulus" (a table key), "hole[].x" (a key of every table in the
/// array of tables [[hole]]), "explosive.*.density" (a key of every sub-table [explosive.NAME]).
#include <array>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/units.hpp"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace brisance::scenario {

/// TOML type a declared key accepts.
enum class ValueKind {
  number,        ///< float or integer, or a string with a unit of `dimension` ("18 GPa")
  integer,       ///< integer
  string,        ///< string, optionally one of `choices`
  boolean,       ///< true / false
  number_array,  ///< array of numbers (each may be a string with a unit)
  point_array,   ///< array of [x, y] pairs of numbers (each may be a string with a unit)
  string_array,  ///< array of strings, each optionally one of `choices`
};

/// One declared scenario key.
struct ParameterDeclaration {
  std::string path;  ///< generic path, e.g. "hole[].diameter"
  ValueKind kind = ValueKind::number;
  Dimension dimension = Dimension::dimensionless;  ///< for number and number_array
  std::optional<std::string> default_value;        ///< TOML/unit text, e.g. "0.5", "free"; none = no default
  std::string doc;                                 ///< one line: what it means (and when it is needed)
  std::vector<std::string> choices;                ///< allowed strings (empty = any)
};

/// The set of declared keys; the single source of truth for validation and the reference.
class ParameterSchema {
public:
  void declare(ParameterDeclaration declaration);
  const std::vector<ParameterDeclaration>& declarations() const { return declarations_; }
  /// The declaration of a generic path, or nullptr.
  const ParameterDeclaration* find(std::string_view generic_path) const;
  /// Prints the reference: one line per key with type, unit, default, meaning and choices.
  void print_reference(std::ostream& out) const;

private:
  std::vector<ParameterDeclaration> declarations_;
};

class ScenarioDocument;

/// A view of one table of the document ("rock", "hole[2]", "explosive.anfo"), present or not;
/// typed getters apply the declared unit and default and throw InputError naming file, line, key.
/// Getting a key that is not declared, or with the getter of another kind, throws std::logic_error.
/// A Section refers to its ScenarioDocument: it is valid while that document lives and is not moved.
class Section {
public:
  /// Concrete path of this table, e.g. "hole[2]".
  const std::string& path() const { return path_; }
  /// True when the key is written in the file (defaults do not count).
  bool has(std::string_view key) const;
  double number(std::string_view key) const;
  /// number(key), which must be strictly positive (InputError "'key' must be positive (got v)").
  double positive(std::string_view key) const;
  std::optional<double> optional_number(std::string_view key) const;  ///< written value or default, else none
  std::int64_t integer(std::string_view key) const;
  std::string string(std::string_view key) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  bool boolean(std::string_view key) const;
  std::vector<double> numbers(std::string_view key) const;
  std::vector<std::array<double, 2>> points(std::string_view key) const;
  std::vector<std::string> strings(std::string_view key) const;
  /// "scenario.toml:12:5 (hole[2].x)" for the key, the table's own location "scenario.toml:3:1 (hole[2])"
  /// if the key is absent, just "scenario.toml" if the table is absent too, and
  /// "scenario.toml (override 'hole.2.x=3')" for a value set by an override.
  std::string where(std::string_view key) const;
  /// Throws InputError "<where(key)>: <message>".
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

private:
  friend class ScenarioDocument;
  Section(const ScenarioDocument* document, std::string path, std::string generic_path, const toml::table* table)
      : document_(document), path_(std::move(path)), generic_path_(std::move(generic_path)), table_(table) {}
  const ScenarioDocument* document_;
  std::string path_;          ///< concrete, e.g. "hole[2]"
  std::string generic_path_;  ///< generic, e.g. "hole[]"
  const toml::table* table_;  ///< nullptr when the table is absent from the file

  /// The written value of a declared key of that kind, else its default (parsed into `holder`),
  /// else nullptr; with the declaration. Throws InputError when the value does not fit.
  std::pair<const toml::node*, const ParameterDeclaration*> lookup(std::string_view key, ValueKind kind,
                                                                   toml::table& holder) const;
  /// Throws InputError "missing key 'domain.width' (length, m): <doc>".
  [[noreturn]] void missing(std::string_view key) const;
};

/// A scenario file parsed with toml++, with `--set key.path=value` overrides applied, and every
/// key validated against the schema (unknown keys, wrong types, bad units, invalid choices).
class ScenarioDocument {
public:
  /// Loads and validates; throws InputError (exit 2) naming the file, line, key and expectation.
  /// Overrides are "key.path=value": value is TOML ("1e-3", "\"20 GPa\"", "true") or, when it is
  /// not valid TOML, a plain string ("20 GPa"); array entries as "hole.0.delay" or "hole[0].delay".
  static ScenarioDocument load(const std::filesystem::path& file, const ParameterSchema& schema,
                               const std::vector<std::string>& overrides = {});
  /// The same from text (tests); `name` stands in for the file name in messages.
  static ScenarioDocument parse(std::string_view text, std::string name, const ParameterSchema& schema,
                                const std::vector<std::string>& overrides = {});

  ScenarioDocument(ScenarioDocument&&) noexcept;
  ScenarioDocument& operator=(ScenarioDocument&&) noexcept;
  ~ScenarioDocument();

  const std::string& file_name() const { return file_name_; }
  const ParameterSchema& schema() const { return *schema_; }
  /// A table such as "rock", "" for the top level (valid even when absent: getters then give defaults).
  Section section(std::string_view name) const;
  bool has_section(std::string_view name) const;
  /// Entries of an array of tables such as [[hole]], in file order.
  std::vector<Section> array(std::string_view name) const;
  /// Sub-tables of a table such as [explosive.anfo], [explosive.emulsion], with their names.
  std::vector<std::pair<std::string, Section>> named_tables(std::string_view name) const;
  /// The document as written plus overrides, re-serialised as TOML (copied to the output folder).
  std::string to_toml() const;

private:
  ScenarioDocument();
  friend class Section;
  std::string file_name_;
  const ParameterSchema* schema_ = nullptr;
  std::unique_ptr<toml::table> root_;
  std::vector<std::pair<std::string, std::string>> overrides_;  ///< concrete key path, override text

  /// Applies one "key.path=value" override to root_ (InputError for undeclared keys).
  void apply_override(const std::string& override_text);
  /// Checks every key against the schema; throws one InputError listing all problems in file order.
  void validate() const;
  struct Problem;  ///< one validation message with its line and column
  /// Appends the problems of one table, given its concrete and generic paths.
  void validate_table(const toml::table& table, const std::string& path, const std::string& generic_path,
                      std::vector<Problem>& problems) const;
  /// "file (override 'k=v')" for an overridden concrete path, else "file:line:col", or "file" without source.
  std::string location(const toml::node* node, std::string_view path) const;
  /// The override text that set a concrete key path, or nullptr.
  const std::string* override_of(std::string_view path) const;
};

}  // namespace brisance::scenario
