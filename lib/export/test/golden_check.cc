// golden_check.c compiled as C++: the generated header and the runtime used from C++.
#include "golden_check.c"
