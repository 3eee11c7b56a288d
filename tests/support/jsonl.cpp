#include "support/jsonl.hpp"

#include <charconv>
#include <fstream>
#include <stdexcept>

namespace tbots::test {
namespace {

class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}

  void skip_blanks() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r' || text_[pos_] == '\n'))
      ++pos_;
  }
  [[nodiscard]] bool at_end() const { return pos_ >= text_.size(); }
  [[nodiscard]] char peek() const { return at_end() ? '\0' : text_[pos_]; }
  char next() {
    if (at_end()) fail("unexpected end");
    return text_[pos_++];
  }
  void expect(char c) {
    if (next() != c) fail(std::string("expected '") + c + "'");
  }
  bool consume(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) return false;
    pos_ += word.size();
    return true;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("JSON: " + why + " at column " + std::to_string(pos_ + 1));
  }

  std::string string_value() {
    expect('"');
    std::string out;
    for (;;) {
      const char c = next();
      if (c == '"') return out;
      if (c != '\\') {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x80) {
          out += c;
        } else {
          --pos_;
          put_code_point(out, utf8_code_point());
        }
        continue;
      }
      const char e = next();
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00) {
            if (!consume("\\u")) fail("lone surrogate");
            const unsigned low = hex4();
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          put_code_point(out, cp);
          break;
        }
        default:
          fail("bad escape");
      }
    }
  }

  JsonScalar scalar() {
    JsonScalar v;
    const char c = peek();
    if (c == '"') {
      v.kind = JsonScalar::Kind::String;
      v.text = string_value();
    } else if (consume("null")) {
      v.kind = JsonScalar::Kind::Null;
    } else if (consume("true")) {
      v.kind = JsonScalar::Kind::Bool;
      v.boolean = true;
    } else if (consume("false")) {
      v.kind = JsonScalar::Kind::Bool;
    } else {
      const std::size_t start = pos_;
      while (!at_end() && std::string_view("+-0123456789.eE").find(peek()) != std::string_view::npos) ++pos_;
      v.kind = JsonScalar::Kind::Number;
      v.text = std::string(text_.substr(start, pos_ - start));
      const auto [end, ec] = std::from_chars(v.text.data(), v.text.data() + v.text.size(), v.number);
      if (v.text.empty() || ec != std::errc() || end != v.text.data() + v.text.size()) fail("bad value");
    }
    return v;
  }

 private:
  unsigned hex4() {
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = next();
      v <<= 4;
      if (h >= '0' && h <= '9')
        v |= static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f')
        v |= static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F')
        v |= static_cast<unsigned>(h - 'A' + 10);
      else
        fail("bad \\u escape");
    }
    return v;
  }

  unsigned utf8_code_point() {
    const auto lead = static_cast<unsigned char>(next());
    int extra = 0;
    unsigned cp = 0;
    if ((lead & 0xE0) == 0xC0) {
      extra = 1;
      cp = lead & 0x1Fu;
    } else if ((lead & 0xF0) == 0xE0) {
      extra = 2;
      cp = lead & 0x0Fu;
    } else if ((lead & 0xF8) == 0xF0) {
      extra = 3;
      cp = lead & 0x07u;
    } else
      fail("bad UTF-8");
    for (int i = 0; i < extra; ++i) {
      const auto b = static_cast<unsigned char>(next());
      if ((b & 0xC0) != 0x80) fail("bad UTF-8");
      cp = (cp << 6) | (b & 0x3Fu);
    }
    return cp;
  }

  static void put_code_point(std::string& out, unsigned cp) {
    if (cp < 0x100) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

const JsonScalar& field(const JsonObject& o, std::string_view name) {
  const auto it = o.find(name);
  if (it == o.end()) throw std::runtime_error("missing field \"" + std::string(name) + "\"");
  return it->second;
}

}  // namespace

JsonObject parse_flat_json_object(std::string_view text) {
  Cursor c(text);
  JsonObject object;
  c.skip_blanks();
  c.expect('{');
  c.skip_blanks();
  if (c.peek() == '}') {
    c.next();
  } else {
    for (;;) {
      c.skip_blanks();
      std::string key = c.string_value();
      c.skip_blanks();
      c.expect(':');
      c.skip_blanks();
      object[std::move(key)] = c.scalar();
      c.skip_blanks();
      const char sep = c.next();
      if (sep == '}') break;
      if (sep != ',') c.fail("expected ',' or '}'");
    }
  }
  c.skip_blanks();
  if (!c.at_end()) c.fail("trailing characters");
  return object;
}

std::vector<RecordedDatagram> read_jsonl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<RecordedDatagram> records;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const JsonObject o = parse_flat_json_object(line);
      RecordedDatagram r;
      r.t_ms = field(o, "t_ms").number;
      r.dir = field(o, "dir").text;
      r.robot = static_cast<int>(field(o, "robot").number);
      r.port = static_cast<int>(field(o, "port").number);
      const JsonScalar& time = field(o, "sim_time");
      if (time.kind == JsonScalar::Kind::Number) r.sim_time = static_cast<long long>(time.number);
      r.data = field(o, "data").text;
      if (const auto it = o.find("note"); it != o.end()) r.note = it->second.text;
      r.line = number;
      records.push_back(std::move(r));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return records;
}

}  // namespace tbots::test
