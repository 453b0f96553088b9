// Compiles the SIL tables, the plant port and the board under the firmware flags.
#include "boards/sil/plant_port.hpp"
#include "boards/sil/sil_board.hpp"
#include "boards/sil/target_config.hpp"  // the static_asserts board <-> target <-> model
