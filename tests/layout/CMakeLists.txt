# SPDX-License-Identifier: GPL-3.0-or-later
# The module layering: no upward include, no other module's private header.
add_test(NAME test_include_layering COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
