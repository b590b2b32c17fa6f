#include "json_value.h"

#include <locale.h>
#include <cstdlib>

namespace fuzz {

const JsonValue *JsonValue::Find(const std::string &key) const {
  for (const auto &m : members)
    if (m.first == key)
      return &m.second;
  return nullptr;
}

int JsonValue::Count(const std::string &key) const {
  int n = 0;
  for (const auto &m : members)
    n += m.first == key;
  return n;
}

namespace {

class Parser {
 public:
  explicit Parser(const std::string &s) : s_(s) {}

  bool Document(JsonValue *out) {
    Space();
    if (!Value(out, 0))
      return false;
    Space();
    return pos_ == s_.size() || Fail("trailing characters");
  }
  const std::string &error() const { return error_; }

 private:
  static constexpr int kMaxDepth = 64;

  bool Fail(const char *what) {
    if (error_.empty())
      error_ = std::string(what) + " at offset " + std::to_string(pos_);
    return false;
  }
  bool More() const { return pos_ < s_.size(); }
  char Peek() const { return More() ? s_[pos_] : '\0'; }
  void Space() {
    while (More() && (Peek() == ' ' || Peek() == '\t' || Peek() == '\n' || Peek() == '\r'))
      ++pos_;
  }
  bool Literal(const char *word) {
    for (const char *p = word; *p; ++p, ++pos_)
      if (Peek() != *p)
        return Fail("bad literal");
    return true;
  }

  bool Value(JsonValue *v, int depth) {
    if (depth > kMaxDepth)
      return Fail("too deep");
    switch (Peek()) {
      case '{':
        return Object(v, depth);
      case '[':
        return Array(v, depth);
      case '"':
        v->type = JsonValue::Type::kString;
        return String(&v->text);
      case 't':
        v->type = JsonValue::Type::kBool;
        v->boolean = true;
        return Literal("true");
      case 'f':
        v->type = JsonValue::Type::kBool;
        return Literal("false");
      case 'n':
        v->type = JsonValue::Type::kNull;
        return Literal("null");
      default:
        return Number(v);
    }
  }

  bool Object(JsonValue *v, int depth) {
    v->type = JsonValue::Type::kObject;
    ++pos_;
    Space();
    if (Peek() == '}') {
      ++pos_;
      return true;
    }
    for (;;) {
      Space();
      std::string key;
      if (Peek() != '"' || !String(&key))
        return Fail("expected a key");
      Space();
      if (Peek() != ':')
        return Fail("expected ':'");
      ++pos_;
      Space();
      JsonValue member;
      if (!Value(&member, depth + 1))
        return false;
      v->members.emplace_back(std::move(key), std::move(member));
      Space();
      if (Peek() == ',') {
        ++pos_;
        continue;
      }
      if (Peek() == '}') {
        ++pos_;
        return true;
      }
      return Fail("expected ',' or '}'");
    }
  }

  bool Array(JsonValue *v, int depth) {
    v->type = JsonValue::Type::kArray;
    ++pos_;
    Space();
    if (Peek() == ']') {
      ++pos_;
      return true;
    }
    for (;;) {
      Space();
      JsonValue item;
      if (!Value(&item, depth + 1))
        return false;
      v->items.push_back(std::move(item));
      Space();
      if (Peek() == ',') {
        ++pos_;
        continue;
      }
      if (Peek() == ']') {
        ++pos_;
        return true;
      }
      return Fail("expected ',' or ']'");
    }
  }

  static int Hex(char c) {
    if (c >= '0' && c <= '9')
      return c - '0';
    if (c >= 'a' && c <= 'f')
      return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
      return c - 'A' + 10;
    return -1;
  }

  // Escapes other than \uXXXX below 0x80 are not needed by the writers' checks: a \u escape
  // of a higher code point is kept as UTF-8.
  bool String(std::string *out) {
    ++pos_;
    for (;;) {
      if (!More())
        return Fail("unterminated string");
      const unsigned char c = static_cast<unsigned char>(s_[pos_++]);
      if (c == '"')
        return true;
      if (c < 0x20)
        return Fail("control character in string");
      if (c != '\\') {
        *out += char(c);
        continue;
      }
      const char e = Peek();
      ++pos_;
      switch (e) {
        case '"':
        case '\\':
        case '/':
          *out += e;
          break;
        case 'b':
          *out += '\b';
          break;
        case 'f':
          *out += '\f';
          break;
        case 'n':
          *out += '\n';
          break;
        case 'r':
          *out += '\r';
          break;
        case 't':
          *out += '\t';
          break;
        case 'u': {
          unsigned code = 0;
          for (int i = 0; i < 4; ++i) {
            const int d = Hex(Peek());
            if (d < 0)
              return Fail("bad \\u escape");
            code = code * 16 + unsigned(d);
            ++pos_;
          }
          if (code >= 0x80)
            return Fail("\\u escape above ASCII (not produced by the writers)");
          *out += char(code);
          break;
        }
        default:
          return Fail("bad escape");
      }
    }
  }

  bool Digits() {
    const size_t start = pos_;
    while (Peek() >= '0' && Peek() <= '9')
      ++pos_;
    return pos_ > start;
  }

  // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  bool Number(JsonValue *v) {
    const size_t start = pos_;
    if (Peek() == '-')
      ++pos_;
    if (Peek() == '0') {
      ++pos_;
    } else if (!Digits()) {
      return Fail("expected a value");
    }
    if (Peek() == '.') {
      ++pos_;
      if (!Digits())
        return Fail("digits expected after '.'");
    }
    if (Peek() == 'e' || Peek() == 'E') {
      ++pos_;
      if (Peek() == '+' || Peek() == '-')
        ++pos_;
      if (!Digits())
        return Fail("digits expected in exponent");
    }
    v->type = JsonValue::Type::kNumber;
    v->text = s_.substr(start, pos_ - start);
    // The grammar above is a subset of strtod's; the C locale is the one JSON's '.' needs.
    static const locale_t c_locale = newlocale(LC_NUMERIC_MASK, "C", locale_t(0));
    v->number = strtod_l(v->text.c_str(), nullptr, c_locale);
    return true;
  }

  const std::string &s_;
  size_t pos_ = 0;
  std::string error_;
};

}  // namespace

bool ParseJson(const std::string &text, JsonValue *out, std::string *error) {
  Parser p(text);
  *out = JsonValue();
  if (p.Document(out))
    return true;
  *error = p.error();
  return false;
}

}  // namespace fuzz
