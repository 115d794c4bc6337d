# SPDX-License-Identifier: GPL-3.0-or-later
hq_module(trim SOURCES kinematics.c problem.c guess.c solve.c stall.c condition.c DEPENDS dynamics atmos LIBS GSL::gsl)
