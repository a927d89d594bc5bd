#pragma once

// The data members of the configuration structs, read from their headers' text (test
// support, compiled into the tests that need it). The schema's tests enumerate the fields
// this way, so that a field added to a header is seen without anyone updating a list:
// dem_fields_test.cc for the engines' structs, schema_keys_test.cc for the line's
// (plant_models/config.h) and the Scenario's own.
//
// A deliberately small reader of the headers' plain structs, not a C++ parser: it finds
// `struct NAME {` outside comments, and in its braces each declaration that ends in `;`
// (or a member function's closing brace) and names a data member: `TYPE NAME`, with an
// optional initialiser (`= ...` or `{...}`). Nested types, aliases, static members and
// functions are no data members.

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace sampleline::scenarios::struct_fields {

/// The file's text; a test failure (and "") when it cannot be read.
std::string ReadText(const std::filesystem::path& path);

/// The source without its comments (string and character literals kept, so that a "//" in
/// one is not taken for a comment).
std::string StripComments(const std::string& src);

struct Member {
  std::string type;  // as written, without the qualifiers of its name ("DemMaterial", "double")
  std::string name;
};

/// Every struct of `src` by name, with its data members in order.
using Structs = std::map<std::string, std::vector<Member>>;
Structs ParseStructs(const std::string& src);

/// The member paths of struct `root` below `prefix` ("dem." gives "dem.material.restitution"):
/// a member whose type is another struct of `structs` is expanded into its members.
std::vector<std::string> MemberPaths(const Structs& structs, const std::string& root,
                                     const std::string& prefix);

/// Member -> the schema keys that bind it.
using Rows = std::map<std::string, std::vector<std::string>>;
/// Member -> why it is deliberately no key.
using NotKeys = std::map<std::string, std::string>;
/// What is wrong between the parsed `members` and the `rows` that bind them, one line a
/// problem: a member with no row (unless it is in `not_keys`), a member in `not_keys` that
/// has a row, a member bound by more than one row, a row on no member, an entry of
/// `not_keys` that is no member. Empty: nothing.
std::vector<std::string> BindingProblems(const std::vector<std::string>& members, const Rows& rows,
                                         const NotKeys& not_keys);

/// The .cc and .h files below each of `dirs`, comments stripped, one after the other;
/// files named in `skip` (by file name) left out.
std::string SourcesBelow(const std::vector<std::filesystem::path>& dirs,
                         const std::set<std::string>& skip = {});

/// Whether `code` reads `name` as a member: `.name` or `->name`, as a whole word.
bool ReadsAsMember(const std::string& code, const std::string& name);

}  // namespace sampleline::scenarios::struct_fields
