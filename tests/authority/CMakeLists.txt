# SPDX-License-Identifier: GPL-3.0-or-later
hq_test(test_authority SOURCES test_authority.c LIBS hq_authority)
