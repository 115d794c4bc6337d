# SPDX-License-Identifier: GPL-3.0-or-later
hq_test(test_hq_criteria SOURCES test_criteria.c LIBS hq_hq)
hq_test(test_hq_names SOURCES test_names.c LIBS hq_hq)
# The command file and the shared command-line helpers are compiled in directly.
hq_test(test_hq_cmd_level SOURCES test_cmd_level.c ${PROJECT_SOURCE_DIR}/src/cli/cmd_level.c
        ${PROJECT_SOURCE_DIR}/src/cli/cli.c LIBS hq_hq)
target_include_directories(test_hq_cmd_level PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
