// Text for messages: numbers as printf's "%.*g" and lists joined by a
// separator. The one home of both (messages name values the same way
// everywhere).
#ifndef IFD_CORE_TEXT_H_
#define IFD_CORE_TEXT_H_

#include <string>
#include <vector>

namespace ifd {

// `value` with `digits` significant digits, as printf's "%.*g" ("%g" for
// the default 6): 0.1, 1e+20, nan.
std::string FormatNumber(double value, int digits = 6);

// The items with `separator` between them: Join({"a", "b"}) is "a, b".
std::string Join(const std::vector<std::string>& items,
                 const std::string& separator = ", ");

}  // namespace ifd

#endif  // IFD_CORE_TEXT_H_
