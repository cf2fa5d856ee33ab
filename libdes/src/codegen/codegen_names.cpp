// Identifier stems and module prefixes for generated C and Structured Text, and names
// quoted for comments (see des/codegen/codegen_names.h). Uniqueness is checked with one name
// index of lower-cased stems: O(total length) expected.

#include "des/codegen/codegen_names.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <string_view>

#include "des/core/alphabet.h"

namespace des {

namespace {

bool is_ascii_alnum(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }
char upper(char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; }

std::string lowered(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), lower);
  return text;
}

// Structured Text forbids "__" and a trailing '_', so runs collapse and ends are cut.
std::string stem(const std::string& name) {
  std::string out;
  bool separated = false;
  for (char c : name) {
    if (!is_ascii_alnum(c)) {
      separated = true;
      continue;
    }
    if (separated && !out.empty()) out += '_';
    separated = false;
    out += c;
  }
  return out.empty() ? "x" : out;
}

// The keywords of IEC 61131-3 (3rd edition, which contains those of the 2nd) and of C99
// that a stem can spell, upper-cased and sorted for binary search. The module prefix
// stands alone as the function block's name, so it must avoid them all.
constexpr std::string_view kReserved[] = {
    "ABSTRACT", "ACTION", "AND", "ANY", "ANY_BIT", "ANY_DATE", "ANY_DERIVED",
    "ANY_ELEMENTARY", "ANY_INT", "ANY_MAGNITUDE", "ANY_NUM", "ANY_REAL", "ANY_STRING",
    "ARRAY", "AT", "AUTO", "BOOL", "BREAK", "BY", "BYTE", "CASE", "CHAR", "CLASS",
    "CONFIGURATION", "CONST", "CONSTANT", "CONTINUE", "DATE", "DATE_AND_TIME", "DEFAULT",
    "DINT", "DO", "DOUBLE", "DT", "DWORD", "ELSE", "ELSIF", "EN", "END_ACTION", "END_CASE",
    "END_CLASS", "END_CONFIGURATION", "END_FOR", "END_FUNCTION", "END_FUNCTION_BLOCK",
    "END_IF", "END_INTERFACE", "END_METHOD", "END_NAMESPACE", "END_PROGRAM", "END_REPEAT",
    "END_RESOURCE", "END_STEP", "END_STRUCT", "END_TRANSITION", "END_TYPE", "END_VAR",
    "END_WHILE", "ENO", "ENUM", "EXIT", "EXTENDS", "EXTERN", "FALSE", "FINAL", "FLOAT",
    "FOR", "FROM", "FUNCTION", "FUNCTION_BLOCK", "F_EDGE", "GOTO", "IF", "IMPLEMENTS",
    "INITIAL_STEP", "INLINE", "INT", "INTERFACE", "INTERNAL", "INTERVAL", "LDATE", "LDT",
    "LINT", "LONG", "LREAL", "LTIME", "LTOD", "LWORD", "METHOD", "MOD", "NAMESPACE",
    "NON_RETAIN", "NOT", "NULL", "OF", "ON", "OR", "OVERLAP", "OVERRIDE", "PRIORITY",
    "PRIVATE", "PROGRAM", "PROTECTED", "PUBLIC", "READ_ONLY", "READ_WRITE", "REAL", "REF",
    "REF_TO", "REGISTER", "REPEAT", "RESOURCE", "RESTRICT", "RETAIN", "RETURN", "R_EDGE",
    "SHORT", "SIGNED", "SINT", "SIZEOF", "STATIC", "STEP", "STRING", "STRUCT", "SUPER",
    "SWITCH", "TASK", "THEN", "THIS", "TIME", "TIME_OF_DAY", "TO", "TOD", "TRANSITION",
    "TRUE", "TYPE", "TYPEDEF", "UDINT", "UINT", "ULINT", "UNION", "UNSIGNED", "UNTIL",
    "USING", "USINT", "VAR", "VAR_ACCESS", "VAR_CONFIG", "VAR_EXTERNAL", "VAR_GLOBAL",
    "VAR_INPUT", "VAR_IN_OUT", "VAR_OUTPUT", "VAR_TEMP", "VOID", "VOLATILE", "WCHAR",
    "WHILE", "WITH", "WORD", "WSTRING", "XOR"};

bool is_reserved(const std::string& word) {
  std::string key(word.size(), ' ');
  std::transform(word.begin(), word.end(), key.begin(), upper);
  return std::binary_search(std::begin(kReserved), std::end(kReserved), std::string_view(key));
}

}  // namespace

std::vector<std::string> identifier_stems(const std::vector<std::string>& names) {
  std::vector<std::string> stems;
  stems.reserve(names.size());
  for (const std::string& name : names) stems.push_back(stem(name));
  // Every plain stem is claimed before any suffix is chosen, so that a suffixed stem
  // never takes the plain stem of a later name; names that are identifiers already
  // claim first, so that mangling another name never renames them.
  EventNameIndex taken;
  taken.reserve(2 * stems.size());
  std::vector<bool> plain(stems.size());
  for (bool identifiers : {true, false})
    for (std::size_t i = 0; i < stems.size(); ++i)
      if ((stems[i] == names[i]) == identifiers) plain[i] = taken.insert(lowered(stems[i])).second;
  for (std::size_t i = 0; i < stems.size(); ++i) {
    if (plain[i]) continue;
    for (unsigned k = 2;; ++k) {
      std::string candidate = stems[i] + "_" + std::to_string(k);
      if (taken.insert(lowered(candidate)).second) {
        stems[i] = std::move(candidate);
        break;
      }
    }
  }
  return stems;
}

std::string module_prefix(const std::string& name) {
  if (std::none_of(name.begin(), name.end(), is_ascii_alnum)) return "supervisor";
  const std::string s = stem(name);
  return (s[0] >= '0' && s[0] <= '9') || is_reserved(s) ? "sup_" + s : s;
}

std::string quoted_for_comment(const std::string& name) {
  std::string out = "\"";
  for (char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7e || c == '"' || c == '\\' || c == '*' || c == '?') {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", byte);
      out += hex;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace des
