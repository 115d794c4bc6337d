# SPDX-License-Identifier: GPL-3.0-or-later
# Control-surface sizing: candidates, the layout that meets every sizing case at least area.
file(GLOB SIZING_SOURCES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS *.c)
hq_module(sizing SOURCES ${SIZING_SOURCES} DEPENDS vlm core LIBS Threads::Threads)
