// The runtime's C sources compiled as C++ (with -Wall -Wextra -Werror -pedantic): proves the
// library is valid C++ as well as C99. The headers give the functions C linkage either way.
#include "../src/arm_kinematics.c"
#include "../src/feedforward_controller.c"
#include "../src/first_order_inverse.c"
#include "../src/map_update.c"
#include "../src/metering.c"
#include "../src/spool_controller.c"
#include "../src/steady_flow.c"
#include "../src/valve_map.c"
#include "../src/zone.c"
