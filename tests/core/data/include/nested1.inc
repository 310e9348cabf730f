level1      1;
#include "sub/nested2.inc"
