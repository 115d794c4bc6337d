# SPDX-License-Identifier: GPL-3.0-or-later
file(GLOB STUDY_SOURCES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS *.c)
hq_module(study SOURCES ${STUDY_SOURCES} DEPENDS authority manoeuvre sim signal plot sizing vlm trim allocation linear model hq io core LIBS Threads::Threads)
