# SPDX-License-Identifier: GPL-3.0-or-later
hq_test(test_sizing SOURCES test_sizing.c LIBS hq_sizing hq_vlm)
# A layout's surfaces as model tables, against the Flying-V model's own lattice tables.
hq_test(test_layout_tables SOURCES test_layout_tables.c LIBS hq_sizing hq_vlm hq_model)
