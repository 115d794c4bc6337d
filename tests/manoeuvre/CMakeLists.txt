# SPDX-License-Identifier: GPL-3.0-or-later
hq_test(test_pilot SOURCES test_pilot.c LIBS hq_manoeuvre hq_trim)
hq_test(test_manoeuvres SOURCES test_manoeuvres.c LIBS hq_manoeuvre hq_trim)
hq_test(test_pull_up SOURCES test_pull_up.c LIBS hq_authority hq_manoeuvre hq_trim)
hq_test(test_f16_bank_to_bank_roll_mode SOURCES test_f16_bank_to_bank_roll_mode.c LIBS hq_manoeuvre hq_trim hq_linear)
hq_test(test_f16_manoeuvres SOURCES test_f16_manoeuvres.c LIBS hq_manoeuvre hq_trim hq_linear)
