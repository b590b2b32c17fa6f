// A strict JSON (RFC 8259) reader for checking what the writers produce: any deviation from
// the grammar is a parse failure, not something to be forgiving about.
#pragma once

#include <string>
#include <vector>

namespace fuzz {

struct JsonValue {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string text;  // kString: decoded; kNumber: as written
  std::vector<JsonValue> items;
  std::vector<std::pair<std::string, JsonValue>> members;  // in order; duplicates kept

  // The first member named `key`, or nullptr (also when this is not an object).
  const JsonValue *Find(const std::string &key) const;
  int Count(const std::string &key) const;
};

// Parses exactly one value, optionally surrounded by whitespace. False (and *error set) on
// anything else.
bool ParseJson(const std::string &text, JsonValue *out, std::string *error);

}  // namespace fuzz
