# SPDX-License-Identifier: GPL-3.0-or-later
# The minimum control authority per manoeuvre and condition.
file(GLOB AUTHORITY_SOURCES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS *.c)
hq_module(authority SOURCES ${AUTHORITY_SOURCES} DEPENDS manoeuvre trim)
