#pragma once
// Where the testbed's data lives: the domain files (graph specs, PDDL domains, robot URDFs) that
// the source tree keeps under domains/. A binary finds them wherever it was built, installed or
// copied to, in this order:
//   1. $TAMP_DATA_DIR, when set and not empty: the folder holding clutter/, hanoi/, robots/, ...;
//   2. <folder of the executable>/../share/tamp/domains, when it exists: the layout
//      `cmake --install` writes (bin/tamp beside share/tamp/domains);
//   3. the source tree's domains/ the build was configured from (a binary run from its build
//      folder).
#include <string>

namespace tamp::common {

/// The domains folder as described above, without a trailing '/'.
std::string domainsDir();

}  // namespace tamp::common
