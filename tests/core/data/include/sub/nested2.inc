level2      2;
// relative to this file's directory (sub/), not to main.dict's
#include "nested3.inc"
