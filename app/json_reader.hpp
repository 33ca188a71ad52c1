// Reads the JSON that the app writes (summary.json: toml++'s json_formatter) back into a toml++
// table, so that `iksph sweep` can read a finished case with the same node API as a scene. A
// small strict reader of RFC 8259 JSON: objects, arrays, strings (escapes, \u with surrogate
// pairs), numbers (an integer when it has no fraction or exponent), true and false; null is
// refused (TOML has none and the app never writes it).
#pragma once

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace iksph_app::json {

/// Thrown on malformed input: the message gives the byte offset.
struct parse_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class reader {
 public:
  explicit reader(std::string_view text) : s_(text) {}

  /// The document, whose top level must be an object.
  toml::table document() {
    skip();
    if (peek() != '{') fail("the document is not a JSON object");
    toml::table t = object();
    skip();
    if (i_ != s_.size()) fail("text after the closing brace");
    return t;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw parse_error("JSON at byte " + std::to_string(i_) + ": " + what);
  }
  [[nodiscard]] char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t'))
      ++i_;
  }
  void expect(char c) {
    skip();
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  bool literal(std::string_view w) {
    if (s_.substr(i_, w.size()) != w) return false;
    i_ += w.size();
    return true;
  }

  toml::table object() {
    toml::table t;
    expect('{');
    skip();
    if (peek() == '}') return ++i_, t;
    for (;;) {
      skip();
      std::string key = string();
      expect(':');
      value([&](auto&& v) { t.insert_or_assign(key, std::forward<decltype(v)>(v)); });
      skip();
      if (peek() == ',') {
        ++i_;
        continue;
      }
      expect('}');
      return t;
    }
  }

  toml::array array() {
    toml::array a;
    expect('[');
    skip();
    if (peek() == ']') return ++i_, a;
    for (;;) {
      value([&](auto&& v) { a.push_back(std::forward<decltype(v)>(v)); });
      skip();
      if (peek() == ',') {
        ++i_;
        continue;
      }
      expect(']');
      return a;
    }
  }

  /// Reads one value and hands it to `sink` as a toml++ node value.
  template <class Sink>
  void value(Sink&& sink) {
    skip();
    const char c = peek();
    if (c == '{') return sink(object());
    if (c == '[') return sink(array());
    if (c == '"') return sink(string());
    if (literal("true")) return sink(true);
    if (literal("false")) return sink(false);
    if (c == '-' || (c >= '0' && c <= '9')) return number(sink);
    fail(literal("null") ? "null has no TOML counterpart" : "expected a value");
  }

  template <class Sink>
  void number(Sink&& sink) {
    const std::size_t start = i_;
    bool real = false;
    if (peek() == '-') ++i_;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '.' || c == 'e' || c == 'E' || c == '+' || (c == '-' && i_ > start))
        real = true;
      else if (c < '0' || c > '9')
        break;
      ++i_;
    }
    const std::string t(s_.substr(start, i_ - start));
    char* end = nullptr;
    if (real) {
      const double v = std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size()) fail("malformed number '" + t + "'");
      return sink(v);
    }
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (end != t.c_str() + t.size() || t == "-") fail("malformed number '" + t + "'");
    return sink(static_cast<std::int64_t>(v));
  }

  static void put_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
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

  unsigned hex4() {
    if (i_ + 4 > s_.size()) fail("truncated \\u escape");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = s_[i_++];
      v <<= 4;
      if (c >= '0' && c <= '9')
        v |= unsigned(c - '0');
      else if (c >= 'a' && c <= 'f')
        v |= unsigned(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        v |= unsigned(c - 'A' + 10);
      else
        fail("bad hex digit in a \\u escape");
    }
    return v;
  }

  std::string string() {
    if (peek() != '"') fail("expected a string");
    ++i_;
    std::string out;
    for (;;) {
      if (i_ >= s_.size()) fail("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) fail("unterminated escape");
      switch (const char e = s_[i_++]) {
        case '"':
        case '\\':
        case '/':
          out += e;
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
          if (cp >= 0xD800 && cp < 0xDC00) {  // a surrogate pair
            if (!literal("\\u")) fail("lone high surrogate");
            const unsigned lo = hex4();
            if (lo < 0xDC00 || lo >= 0xE000) fail("bad low surrogate");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          put_utf8(out, cp);
          break;
        }
        default:
          fail(std::string("unknown escape '\\") + e + "'");
      }
    }
  }
};

/// Parses `text` (a JSON object) into a table; throws parse_error.
inline toml::table parse(std::string_view text) { return reader(text).document(); }

}  // namespace iksph_app::json
