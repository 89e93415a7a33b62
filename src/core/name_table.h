// The lookup of the project's explicit tables (no self-registration): the
// maneuvers, force laws, trim kinds, constraint types, problems and
// solvers are each a table of rows with a `name` member (a std::string or
// a C string), found and listed by it here.
#ifndef IFD_CORE_NAME_TABLE_H_
#define IFD_CORE_NAME_TABLE_H_

#include <iterator>
#include <string>
#include <vector>

#include "ifd/core/text.h"

namespace ifd {

// The row of `table` named `name`; nullptr if there is none.
template <typename Table>
auto FindByName(const Table& table, const std::string& name)
    -> decltype(&*std::begin(table)) {
  for (const auto& row : table) {
    if (name == row.name) return &row;
  }
  return nullptr;
}

// The rows' names in order, joined by ", " (for messages and --help).
template <typename Table>
std::string NamesOf(const Table& table) {
  std::vector<std::string> names;
  for (const auto& row : table) names.emplace_back(row.name);
  return Join(names);
}

}  // namespace ifd

#endif  // IFD_CORE_NAME_TABLE_H_
