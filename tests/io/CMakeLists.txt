# SPDX-License-Identifier: GPL-3.0-or-later
# The YAML reader: large mappings (the duplicate-key check in linear time), written into the build folder.
hq_test(test_yaml_keys SOURCES test_yaml_keys.c LIBS hq_io ARGS ${CMAKE_CURRENT_BINARY_DIR})
