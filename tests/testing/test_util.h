// The unit tests' shared helpers, by purpose (namespace ifd::test; not
// "testing": inside namespace ifd that name would shadow GoogleTest's
// ::testing):
//   ifd/testing/random_states.h  seeded random states, quaternion
//                                helpers, parameter blocks (src/testing/)
//   ifd/testing/cost_function_checks.h  evaluation, Ridders Jacobian
//                                checks, every entry written
//   ifd/testing/residual_contract.h  the contract check of a residual
//   tests/testing/laws.h         force laws for tests
//   tests/testing/a4d.h          the A-4D data in code
//   tests/testing/constraints.h  a maneuver's constraints on a small grid
#ifndef IFD_TESTS_TESTING_TEST_UTIL_H_
#define IFD_TESTS_TESTING_TEST_UTIL_H_

#include "ifd/testing/cost_function_checks.h"
#include "ifd/testing/random_states.h"
#include "ifd/testing/residual_contract.h"
#include "tests/testing/a4d.h"
#include "tests/testing/constraints.h"
#include "tests/testing/laws.h"

#endif  // IFD_TESTS_TESTING_TEST_UTIL_H_
