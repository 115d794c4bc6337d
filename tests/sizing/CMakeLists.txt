# SPDX-License-Identifier: GPL-3.0-or-later
hq_test(test_sizing SOURCES test_sizing.c LIBS hq_sizing hq_vlm)
