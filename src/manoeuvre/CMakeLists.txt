# SPDX-License-Identifier: GPL-3.0-or-later
# The offline pilot and the sizing manoeuvres.
file(GLOB MANOEUVRE_SOURCES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS *.c)
hq_module(manoeuvre SOURCES ${MANOEUVRE_SOURCES} DEPENDS sim trim dynamics core)
