#include "tracer/scene/ply_structure.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "tracer/base/error.h"
#include "tracer/base/split_words.h"
#include "tracer/scene/scene_limits.h"

namespace tracer {
namespace {

// A PLY header is text lines; a longer one is no mesh header.
constexpr size_t kMaxPlyHeaderBytes = size_t(1) << 20;
// Assimp reads an element's count into 32 bits.
constexpr uint64_t kMaxPlyElementCount = (uint64_t(1) << 32) - 1;
// strtoul10_64 (Assimp's integer part of a float) returns 0 without moving on
// when its digits overflow 64 bits; 19 digits cannot.
constexpr size_t kMaxFloatDigits = 19;

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

// One of PLY's number types.
struct PlyType {
  std::string_view name;
  size_t bytes = 0;
  bool is_signed = false;
  bool is_float = false;
};

std::optional<PlyType> ply_type(std::string_view name) {
  struct Named {
    std::string_view name, alias;
    size_t bytes;
    bool is_signed, is_float;
  };
  static constexpr Named kTypes[] = {
      {"char", "int8", 1, true, false},    {"uchar", "uint8", 1, false, false},
      {"short", "int16", 2, true, false},  {"ushort", "uint16", 2, false, false},
      {"int", "int32", 4, true, false},    {"uint", "uint32", 4, false, false},
      {"float", "float32", 4, true, true}, {"double", "float64", 8, true, true}};
  for (const Named& type : kTypes)
    if (name == type.name || name == type.alias)
      return PlyType{type.name, type.bytes, type.is_signed, type.is_float};
  return std::nullopt;
}

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count;  // a list's count
  PlyType item;   // the value, or a list's items
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  size_t line = 0;
  std::vector<PlyProperty> properties;
  size_t data_begin = 0, data_end = 0;  // its bytes in the file, found by the walk
};

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  size_t body = 0;       // offset of the first byte after the header
  size_t body_line = 0;  // line number of the body's first line (ASCII)
};

// Assimp's line reader ends a line at '\n', '\r', NUL or form feed, then
// skips to the next '\n': only printable text, tabs and "\r\n" keep its
// lines the file's lines.
std::optional<char> unreadable_byte(std::string_view line) {
  for (const char c : line)
    if (c != '\t' && (c < ' ' || c > '~')) return c;
  return std::nullopt;
}

std::string byte_text(char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  const auto value = static_cast<unsigned char>(c);
  return std::string("byte 0x") + kHex[value >> 4] + kHex[value & 15];
}

std::string text_of(std::string_view word) {
  constexpr size_t kShown = 40;
  return "'" + std::string(word.substr(0, kShown)) + (word.size() > kShown ? "...'" : "'");
}

// Element and property names: a letter or '_', then letters, digits, '_'.
bool is_name(std::string_view text) {
  const auto letter = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  return !text.empty() && letter(text[0]) && std::all_of(text.begin(), text.end(), [&](char c) {
    return letter(c) || (c >= '0' && c <= '9');
  });
}

bool all_digits(std::string_view text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The value of a run of at most 19 digits (no overflow), or nothing.
std::optional<uint64_t> digits_value(std::string_view digits) {
  if (!all_digits(digits) || digits.size() > kMaxFloatDigits) return std::nullopt;
  uint64_t value = 0;
  for (const char c : digits) value = value * 10 + uint64_t(c - '0');
  return value;
}

bool equals_ignoring_case(std::string_view text, std::string_view lower) {
  return text.size() == lower.size() && std::equal(text.begin(), text.end(), lower.begin(),
                                                   [](char a, char b) { return (a | 0x20) == b; });
}

// Whether Assimp's fast_atoreal_move reads all of `word`: a sign, then
// nan/inf/infinity, or digits (at most 19) with an optional '.' and fraction,
// or '.' and digits; then an optional exponent of at most 19 digits.
bool is_whole_float(std::string_view word) {
  size_t at = 0;
  const auto digits = [&] {
    const size_t from = at;
    while (at < word.size() && word[at] >= '0' && word[at] <= '9') ++at;
    return at - from;
  };
  if (at < word.size() && (word[at] == '+' || word[at] == '-')) ++at;
  const std::string_view unsigned_word = word.substr(at);
  if (equals_ignoring_case(unsigned_word, "nan") || equals_ignoring_case(unsigned_word, "inf") ||
      equals_ignoring_case(unsigned_word, "infinity"))
    return true;
  const size_t whole = digits();
  size_t fraction = 0;
  if (at < word.size() && word[at] == '.') {
    ++at;
    fraction = digits();
  }
  if (whole > kMaxFloatDigits || (whole == 0 && fraction == 0)) return false;
  if (at < word.size() && (word[at] == 'e' || word[at] == 'E')) {
    ++at;
    if (at < word.size() && (word[at] == '+' || word[at] == '-')) ++at;
    const size_t power = digits();
    if (power == 0 || power > kMaxFloatDigits) return false;
  }
  return at == word.size();
}

// The integer in `word` if Assimp's strtoul10 / strtol10 read all of it and
// it is in `type`'s range; a negative value comes back in *negative.
std::optional<uint64_t> whole_integer(std::string_view word, const PlyType& type, bool* negative) {
  *negative = false;
  if (type.is_signed && !word.empty() && (word[0] == '+' || word[0] == '-')) {
    *negative = word[0] == '-';
    word.remove_prefix(1);
  }
  const std::optional<uint64_t> value = word.size() <= 10 ? digits_value(word) : std::nullopt;
  if (!value) return std::nullopt;
  const unsigned bits = unsigned(type.bytes * 8);
  // strtol10 negates an int: -2^31 would overflow it, -128 fits a char.
  const uint64_t most = !type.is_signed          ? (uint64_t(1) << bits) - 1
                        : *negative && bits < 32 ? uint64_t(1) << (bits - 1)
                                                 : (uint64_t(1) << (bits - 1)) - 1;
  if (*value > most) return std::nullopt;
  return value;
}

PlyHeader read_ply_header(const std::string& bytes, const std::string& path) {
  const auto fail = [&](size_t line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
  };
  if (bytes.compare(0, 3, "ply") != 0 || bytes.size() < 4 || (bytes[3] != '\n' && bytes[3] != '\r'))
    throw InputError(path + ": not a PLY file (it does not start with 'ply')");
  PlyHeader header;
  bool have_format = false, faces_seen = false, crlf = false;
  size_t number = 0;
  for (size_t at = 0;;) {
    if (at >= bytes.size() || at >= kMaxPlyHeaderBytes)
      throw InputError(path + ": no 'end_header' line in the first " +
                       std::to_string(std::min(bytes.size(), kMaxPlyHeaderBytes)) +
                       " bytes: not a PLY header");
    ++number;
    size_t next = bytes.find('\n', at);
    if (next == std::string::npos) next = bytes.size();
    std::string_view line(bytes.data() + at, next - at);
    at = next + 1;
    if (!line.empty() && line.back() == '\r' && next < bytes.size()) {
      line.remove_suffix(1);
      crlf = true;
    }
    if (const auto bad = unreadable_byte(line))
      fail(number, byte_text(*bad) + " in the header: a PLY header is text lines");
    const std::vector<std::string_view> words = split_words(line);
    const std::string_view key = words.empty() ? std::string_view() : words[0];
    // The header ends at a line that is "end_header" and nothing else (a
    // comment may contain the word; Assimp then searched past the file).
    if (key == "end_header" && words.size() == 1) {
      header.body = std::min(at, bytes.size());
      header.body_line = number + 1;
      break;
    }
    if (number == 1 || key == "comment" || key == "obj_info") continue;  // line 1 is "ply"
    if (key.empty()) fail(number, "a blank line in the header");
    // Assimp trusts the header's shape: a second 'ply' and 'format' inside
    // it made Assimp free memory it never allocated (found by the fuzzer).
    // So the header is the grammar of Bourke's PLY: one 'format' line
    // before any element, elements and properties named once each.
    if (key == "format") {
      if (have_format) fail(number, "a second 'format' line");
      if (!header.elements.empty()) fail(number, "the 'format' line comes after an element");
      if (words.size() != 3 || words[2] != "1.0")
        fail(number, "a format line is 'format FORMAT 1.0'");
      const std::string_view format = words.size() > 1 ? words[1] : std::string_view();
      if (format == "ascii") {
        header.format = PlyFormat::ascii;
      } else if (format == "binary_little_endian") {
        header.format = PlyFormat::binary_little_endian;
      } else if (format == "binary_big_endian") {
        header.format = PlyFormat::binary_big_endian;
      } else {
        fail(number, "unknown PLY format " + text_of(format));
      }
      have_format = true;
    } else if (!have_format) {
      fail(number, "the header needs its 'format' line before " + text_of(key));
    } else if (key == "element") {
      PlyElement element;
      element.name = words.size() > 1 ? std::string(words[1]) : std::string();
      const std::string_view count = words.size() > 2 ? words[2] : std::string_view();
      const std::optional<uint64_t> value = digits_value(count);
      if (words.size() != 3 || !value)
        fail(number, "element " + text_of(element.name) + " has no count a PLY can hold (" +
                         text_of(count) + ")");
      if (!is_name(element.name))
        fail(number, "element name " + text_of(element.name) + " is no name");
      for (const PlyElement& other : header.elements)
        if (other.name == element.name) fail(number, "a second element " + text_of(element.name));
      element.count = *value;
      element.line = number;
      if (element.name == "face") faces_seen = true;
      if (element.name == "vertex" && faces_seen)
        fail(number, "vertices are declared after faces (Assimp reads them first)");
      header.elements.push_back(element);
    } else if (key == "property") {
      if (header.elements.empty()) fail(number, "a property before any element");
      PlyProperty property;
      property.list = words.size() > 1 && words[1] == "list";
      const size_t item_word = property.list ? 3 : 1;
      if (words.size() != item_word + 2)
        fail(number, "a property line is 'property TYPE NAME' or 'property list COUNT ITEM NAME'");
      const auto item = ply_type(words[item_word]);
      if (!item) fail(number, "unknown property type " + text_of(words[item_word]));
      property.item = *item;
      property.name = std::string(words.back());
      if (!is_name(property.name))
        fail(number, "property name " + text_of(property.name) + " is no name");
      for (const PlyProperty& other : header.elements.back().properties)
        if (other.name == property.name)
          fail(number, "a second property " + text_of(property.name));
      if (property.list) {
        const auto count = ply_type(words[2]);
        if (!count || count->is_float)
          fail(number, "a list's count needs an integer type, not " + text_of(words[2]));
        property.count = *count;
      }
      header.elements.back().properties.push_back(property);
    } else {
      fail(number, text_of(key) + " is no PLY header keyword");
    }
  }
  if (!have_format) throw InputError(path + ": a PLY header needs a 'format' line");
  // Assimp's binary data starts one byte after "end_header": a '\r' would
  // shift every value by one.
  if (crlf && header.format != PlyFormat::ascii)
    throw InputError(path + ": a binary PLY's header lines end with '\\r\\n'; Assimp needs '\\n'");

  const uint64_t body_bytes = bytes.size() - header.body;
  uint64_t need = 0;
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex")
      for (const std::string_view axis : {"x", "y", "z"})
        if (std::none_of(element.properties.begin(), element.properties.end(),
                         [&](const PlyProperty& p) { return !p.list && p.name == axis; }))
          fail(element.line, "the vertices have no x, y and z");
    if (element.name == "vertex" && element.count > kMaxSceneVertices)
      fail(element.line, std::to_string(element.count) + " vertices; tracelab holds at most " +
                             std::to_string(kMaxSceneVertices));
    if (element.name == "face" && element.count > kMaxSceneTriangles)
      fail(element.line, std::to_string(element.count) + " faces; tracelab holds at most " +
                             std::to_string(kMaxSceneTriangles));
    if (element.count > kMaxPlyElementCount)
      fail(element.line, std::to_string(element.count) + " " + element.name +
                             " elements; Assimp counts at most 2^32 - 1");
    // The fewest bytes an element takes: binary, its fixed part (a list at
    // least its count); ASCII, one character per value, and a line. An
    // element of no properties counts as one byte, so its count is bounded too.
    uint64_t each = header.format == PlyFormat::ascii ? 1 : 0;
    for (const PlyProperty& property : element.properties)
      each += header.format == PlyFormat::ascii ? 1
              : property.list                   ? property.count.bytes
                                                : property.item.bytes;
    each = std::max<uint64_t>(each, 1);
    if (element.count > body_bytes / each || element.count * each > body_bytes - need)
      fail(element.line, "the header claims " + std::to_string(element.count) + " " + element.name +
                             " elements, more than the " + std::to_string(body_bytes) +
                             " bytes after it can hold");
    need += element.count * each;
  }
  return header;
}

void check_ascii_body(const std::string& bytes, PlyHeader& header, const std::string& path) {
  size_t at = header.body;
  size_t number = header.body_line;
  for (PlyElement& element : header.elements) {
    element.data_begin = std::min(at, bytes.size());
    for (uint64_t index = 0; index < element.count; ++index, ++number) {
      const auto fail = [&](const std::string& what) {
        throw InputError(path + ":" + std::to_string(number) + ": " + element.name + " " +
                         std::to_string(index) + ": " + what);
      };
      if (at >= bytes.size())
        throw InputError(path + ":" + std::to_string(number) + ": the file ends after " +
                         std::to_string(index) + " of the " + std::to_string(element.count) + " " +
                         element.name + " lines");
      size_t next = bytes.find('\n', at);
      if (next == std::string::npos) next = bytes.size();
      std::string_view line(bytes.data() + at, next - at);
      at = next + 1;
      if (!line.empty() && line.back() == '\r' && next < bytes.size()) line.remove_suffix(1);
      if (const auto bad = unreadable_byte(line))
        fail(byte_text(*bad) + " in an ASCII PLY's data, which is text lines");
      // The line's values, read in place: one pass, no copies.
      size_t cursor = 0;
      const auto skip_spaces = [&] {
        while (cursor < line.size() && (line[cursor] == ' ' || line[cursor] == '\t')) ++cursor;
      };
      skip_spaces();
      if (cursor == line.size()) fail("a blank line; each element is one line of values");
      const auto next_word = [&](const PlyType& type, bool* negative) {
        skip_spaces();
        if (cursor == line.size())
          fail("the line has " + std::to_string(split_words(line).size()) +
               " values; the header's properties need more");
        const size_t from = cursor;
        while (cursor < line.size() && line[cursor] != ' ' && line[cursor] != '\t') ++cursor;
        const std::string_view text = line.substr(from, cursor - from);
        if (type.is_float) {
          if (!is_whole_float(text)) fail(text_of(text) + " is no " + std::string(type.name));
          return uint64_t(0);
        }
        const std::optional<uint64_t> value = whole_integer(text, type, negative);
        if (!value)
          fail(text_of(text) + " is no " + std::string(type.name) + " (an integer in its range)");
        return *value;
      };
      bool negative = false;
      for (const PlyProperty& property : element.properties) {
        if (!property.list) {
          next_word(property.item, &negative);
          continue;
        }
        const uint64_t items = next_word(property.count, &negative);
        // Assimp sizes the list by its count before reading an item: the
        // count must be no more than the values left could be, each at
        // least two characters with its separator (then each is read).
        if (negative) fail("a list with a negative count");
        if (items > (line.size() - cursor) / 2)
          fail("a list of " + std::to_string(items) + " values, but the line holds " +
               std::to_string(split_words(line.substr(cursor)).size()) + " more");
        for (uint64_t item = 0; item < items; ++item) next_word(property.item, &negative);
      }
      // Values past the last property are ignored, as Assimp does.
    }
    element.data_end = std::min(at, bytes.size());
  }
}

// An unsigned integer of `type` at `at`; a signed type's negative values
// come back with *negative set.
uint64_t binary_integer(const std::string& bytes, size_t at, const PlyType& type, bool big_endian,
                        bool* negative) {
  uint64_t value = 0;
  for (size_t b = 0; b < type.bytes; ++b) {
    const size_t from = big_endian ? b : type.bytes - 1 - b;
    value = (value << 8) | uint64_t(static_cast<unsigned char>(bytes[at + from]));
  }
  const uint64_t sign = uint64_t(1) << (type.bytes * 8 - 1);
  *negative = type.is_signed && (value & sign) != 0;
  return value;
}

void check_binary_body(const std::string& bytes, PlyHeader& header, const std::string& path) {
  const bool big_endian = header.format == PlyFormat::binary_big_endian;
  size_t at = header.body;
  for (PlyElement& element : header.elements) {
    element.data_begin = at;
    const bool has_list = std::any_of(element.properties.begin(), element.properties.end(),
                                      [](const PlyProperty& p) { return p.list; });
    const auto ends = [&](uint64_t index) {
      throw InputError(path + ": byte " + std::to_string(at) + ": the file ends inside " +
                       element.name + " " + std::to_string(index) + " of " +
                       std::to_string(element.count));
    };
    if (!has_list) {
      uint64_t each = 0;
      for (const PlyProperty& property : element.properties) each += property.item.bytes;
      // read_ply_header bounded count * each by the body's size.
      if (element.count * each > bytes.size() - at) ends((bytes.size() - at) / each);
      at += size_t(element.count * each);
      element.data_end = at;
      continue;
    }
    for (uint64_t index = 0; index < element.count; ++index) {
      for (const PlyProperty& property : element.properties) {
        const size_t fixed = property.list ? property.count.bytes : property.item.bytes;
        if (fixed > bytes.size() - at) ends(index);
        if (!property.list) {
          at += fixed;
          continue;
        }
        bool negative = false;
        const uint64_t items = binary_integer(bytes, at, property.count, big_endian, &negative);
        at += fixed;
        const uint64_t left = bytes.size() - at;
        // Assimp sizes the list by its count before reading an item.
        if (negative || items > left / property.item.bytes)
          throw InputError(path + ": byte " + std::to_string(at - fixed) + ": " + element.name +
                           " " + std::to_string(index) + " has a list of " +
                           (negative ? "negative size" : std::to_string(items) + " items") +
                           ", more than the " + std::to_string(left) + " bytes left");
        at += size_t(items * property.item.bytes);
      }
    }
    element.data_end = at;
  }
}

// The elements tracelab reads; Assimp is given only these.
bool is_read(const PlyElement& element) {
  return element.name == "vertex" || element.name == "face";
}

// The file as Assimp gets it: the header rewritten from what was read, and
// the data of the elements is_read() only.
std::string vertices_and_faces(const std::string& bytes, const PlyHeader& header) {
  static constexpr std::string_view kFormats[] = {"ascii", "binary_little_endian",
                                                  "binary_big_endian"};
  std::string out = "ply\nformat " + std::string(kFormats[int(header.format)]) + " 1.0\n";
  for (const PlyElement& element : header.elements) {
    if (!is_read(element)) continue;
    out += "element " + element.name + " " + std::to_string(element.count) + "\n";
    for (const PlyProperty& property : element.properties)
      out += "property " +
             (property.list ? "list " + std::string(property.count.name) + " " : std::string()) +
             std::string(property.item.name) + " " + property.name + "\n";
  }
  out += "end_header\n";
  for (const PlyElement& element : header.elements) {
    if (!is_read(element)) continue;
    out.append(bytes, element.data_begin, element.data_end - element.data_begin);
    // An ASCII file's last line may have had no line end.
    if (header.format == PlyFormat::ascii && !out.empty() && out.back() != '\n') out += '\n';
  }
  return out;
}

}  // namespace

std::string screened_ply(const std::string& bytes, const std::string& path,
                         const WarningSink& warn) {
  PlyHeader header = read_ply_header(bytes, path);
  if (header.format == PlyFormat::ascii)
    check_ascii_body(bytes, header, path);
  else
    check_binary_body(bytes, header, path);
  std::string ignored;
  for (const PlyElement& element : header.elements)
    if (!is_read(element)) ignored += (ignored.empty() ? "'" : ", '") + element.name + "'";
  if (!ignored.empty())
    warn(path + ": ignored the elements " + ignored + " (tracelab reads 'vertex' and 'face')");
  if (std::none_of(header.elements.begin(), header.elements.end(),
                   [](const PlyElement& e) { return e.name == "vertex"; }))
    throw InputError(path + ": no 'vertex' element");
  return vertices_and_faces(bytes, header);
}

}  // namespace tracer
