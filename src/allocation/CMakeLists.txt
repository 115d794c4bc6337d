# SPDX-License-Identifier: GPL-3.0-or-later
# Run-time control allocation: WLS active set, redistributed pseudo-inverse, the control-law type,
# the allocation over a whole manoeuvre (CHOLMOD, with LAPACK's dense Cholesky as its reference).
file(GLOB ALLOCATION_SOURCES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS *.c)
hq_module(allocation SOURCES ${ALLOCATION_SOURCES} DEPENDS dynamics LIBS ${CHOLMOD_LIBRARIES} ${LAPACK_LIBRARIES} lapacke)
