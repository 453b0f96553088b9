// Compiles the HRP-4 tables and their static_asserts under the firmware flags.
#include "boards/hrp4/hrp4_board.hpp"
