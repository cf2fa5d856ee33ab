#pragma once
// Names for generated code (des/codegen/codegen.h): event, state and module names turned into
// identifiers that are valid in both C99 and IEC 61131-3 Structured Text and unique
// without regard to case, and names quoted for comments of either language. O(total
// length of the names) expected.

#include <string>
#include <vector>

namespace des {

/// The identifier stems of `names`, in order, by the rule of docs/cli.md (des codegen):
/// each run of characters other than ASCII letters and digits becomes one '_', leading
/// and trailing ones are dropped, and an empty result is "x". Stems are compared
/// ignoring case. Each distinct stem is kept by one name: the first that is its stem
/// unchanged, else the first to have it; every other name gets the least suffix "_K"
/// (K = 2, 3, ...) that no name has or took, in order. Stems are used after a prefix
/// ("sf_EVENT_"), so they may start with a digit or be reserved words.
std::vector<std::string> identifier_stems(const std::vector<std::string>& names);

/// The identifier of a generated module named `name` (--name, or a file stem): its stem,
/// with "sup_" before it when it starts with a digit or is, ignoring case, a reserved
/// word of C99 or Structured Text; "supervisor" when `name` has no letter or digit.
std::string module_prefix(const std::string& name);

/// `name` in double quotes for a comment: '"', '\\', '*', '?' and bytes outside
/// printable ASCII are written \xHH, so that no name can end a C or ST comment or a
/// line, nor form a C trigraph.
std::string quoted_for_comment(const std::string& name);

}  // namespace des
