// Compiles HRP-4's tables and their static_asserts under the firmware flags.
#include "boards/hrp4/hrp4_iob.hpp"
