# SPDX-License-Identifier: GPL-3.0-or-later
# Out of memory at every allocation site in turn (test_oom.c): the model loader, trim,
# linearizer, studies and the hqkit command in-process. Every malloc/calloc/realloc/free and the
# libc calls that allocate (strdup, strndup, open_memstream, fopen) of the program and the static
# hq_* libraries go through tests/alloc_fail.h (GNU ld --wrap); allocations inside the shared
# libyaml, GSL, OpenBLAS/LAPACKE and libc are not seen.
# Every allocation fails in turn; under the sanitizers (ten times slower) the operations that
# allocate thousands of times fail at every 10th allocation, every new call site and the first
# 200 (test_oom.c).
if(HQ_SANITIZE)
  set(HQ_OOM_STRIDE 10)
else()
  set(HQ_OOM_STRIDE 1)
endif()
hq_test(test_oom SOURCES test_oom.c ${PROJECT_SOURCE_DIR}/src/cli/cmd_modes.c ${PROJECT_SOURCE_DIR}/src/cli/cmd_run.c
        ${PROJECT_SOURCE_DIR}/src/cli/cli.c ${PROJECT_SOURCE_DIR}/src/cli/cli_aircraft.c
        ${PROJECT_SOURCE_DIR}/src/cli/cli_condition.c LIBS hq_study ARGS ${CMAKE_CURRENT_BINARY_DIR}/tmp ${HQ_OOM_STRIDE})
target_include_directories(test_oom PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
target_link_options(test_oom PRIVATE -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free
                    -Wl,--wrap=strdup,--wrap=strndup,--wrap=open_memstream,--wrap=fopen)
