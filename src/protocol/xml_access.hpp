#pragma once
// Typed, strict access to pugixml nodes with errors that name the element path and the attribute:
// datagrams "Measures/Sensors/IRSensor@Value", files "labs/x.xml:12: Wall/Corner@X".
#include <optional>
#include <pugixml.hpp>
#include <string>
#include <string_view>

#include "tbots/core/result.hpp"

namespace tbots::protocol::detail {

/// Knows how to name a place: a path inside a datagram, or file:line + path (root omitted) inside a file.
class Locator {
 public:
  /// Datagram mode: paths include the root element.
  Locator() = default;
  /// File mode: text is the file's content (kept by reference; must outlive the Locator).
  Locator(std::string file, std::string_view text) : file_(std::move(file)), text_(text), file_mode_(true) {}

  /// "Root/Child/Node@attribute" (datagram) or "file:line: Child/Node@attribute" (file).
  [[nodiscard]] std::string where(pugi::xml_node node, std::string_view attribute = {}) const;
  /// An Error at node/attribute.
  [[nodiscard]] Error error(pugi::xml_node node, std::string_view attribute, std::string what) const;
  /// "file:line" of a byte offset (file mode) or "byte N" (datagram mode).
  [[nodiscard]] std::string at_offset(std::ptrdiff_t offset) const;
  [[nodiscard]] bool file_mode() const { return file_mode_; }

 private:
  std::string file_;
  std::string_view text_;
  bool file_mode_ = false;
};

/// Parses text as one XML element (declaration, comments and surrounding blanks allowed). Not well-formed,
/// no element, two root elements or text outside the root give an Error. Bytes are taken as they are
/// (Latin-1 stays Latin-1: no encoding conversion).
Status parse_document(pugi::xml_document& doc, std::string_view text, unsigned flags, const Locator& locator);

/// The document's root element (precondition: parse_document succeeded).
pugi::xml_node root_element(const pugi::xml_document& doc);

/// True for a text node made only of blanks (kept by parse_ws_pcdata).
bool is_blank_text(pugi::xml_node node);
/// True for pcdata/cdata nodes.
bool is_text(pugi::xml_node node);

/// Concatenated text of node's pcdata/cdata children; an element child is an Error.
Result<std::string> text_content(pugi::xml_node node, const Locator& locator);

/// A required attribute's raw value.
Result<std::string> required_string(pugi::xml_node node, const char* name, const Locator& locator);
/// A required finite number.
Result<double> required_number(pugi::xml_node node, const char* name, const Locator& locator);
/// An optional finite number (absent -> nullopt, present but bad -> Error).
Result<std::optional<double>> optional_number(pugi::xml_node node, const char* name, const Locator& locator);
/// A required integer within [min, max].
Result<long long> required_integer(pugi::xml_node node, const char* name, long long min, long long max,
                                   const Locator& locator);
/// An optional integer within [min, max].
Result<std::optional<long long>> optional_integer(pugi::xml_node node, const char* name, long long min,
                                                  long long max, const Locator& locator);
/// A required two-valued attribute: exactly yes_text -> true, exactly no_text -> false, else Error.
Result<bool> required_flag(pugi::xml_node node, const char* name, const char* yes_text, const char* no_text,
                           const Locator& locator);
/// An optional two-valued attribute.
Result<std::optional<bool>> optional_flag(pugi::xml_node node, const char* name, const char* yes_text,
                                          const char* no_text, const Locator& locator);

/// Checks that every attribute of node is one of the allowed names (files are strict about typos).
Status only_attributes(pugi::xml_node node, std::initializer_list<std::string_view> allowed,
                       const Locator& locator);

/// XML-escapes & < > " and tab, LF, CR (as character references) for an attribute value: a no-op on the
/// names and paths the official tools use.
std::string escape_attribute(std::string_view text);

}  // namespace tbots::protocol::detail
