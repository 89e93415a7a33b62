// The unit tests' shared helpers, by purpose (namespace ifd::test; not
// "testing": inside namespace ifd that name would shadow GoogleTest's
// ::testing):
//   tests/testing/random.h       seeded random states, quaternion helpers,
//                                parameter blocks
//   tests/testing/jacobians.h    evaluation, Ridders Jacobian checks, every
//                                entry written
//   tests/testing/laws.h         force laws for tests
//   tests/testing/a4d.h          the A-4D data in code
//   tests/testing/constraints.h  a maneuver's constraints on a small grid
#ifndef IFD_TESTS_TESTING_TEST_UTIL_H_
#define IFD_TESTS_TESTING_TEST_UTIL_H_

#include "tests/testing/a4d.h"
#include "tests/testing/constraints.h"
#include "tests/testing/jacobians.h"
#include "tests/testing/laws.h"
#include "tests/testing/random.h"

#endif  // IFD_TESTS_TESTING_TEST_UTIL_H_
