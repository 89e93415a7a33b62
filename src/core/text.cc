#include "ifd/core/text.h"

#include <cstdio>

namespace ifd {

std::string FormatNumber(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
  return buffer;
}

std::string Join(const std::vector<std::string>& items,
                 const std::string& separator) {
  std::string joined;
  for (size_t k = 0; k < items.size(); ++k) {
    if (k > 0) joined += separator;
    joined += items[k];
  }
  return joined;
}

}  // namespace ifd
