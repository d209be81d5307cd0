// Compile-time guard that every Bullet header is seen in double precision (btScalar == double).
#pragma once

#ifndef BT_USE_DOUBLE_PRECISION
#error "passid::sim_bridge needs Bullet in double precision: define BT_USE_DOUBLE_PRECISION"
#endif

#include <LinearMath/btScalar.h>

// Mixing the float and the double builds of Bullet corrupts memory silently: the libraries
// linked are the *-float64 ones, so the headers must agree.
static_assert(sizeof(btScalar) == 8, "Bullet must be used in double precision (*-float64)");
