# tests/target -- the runtime and the generated C99 on Cortex-M, in QEMU (issue 15 sec. 1).
#   target_record_vectors (host) runs the host runtime in closed loop and writes the recorded
#   samples, the parameters and the generated C into gen/;
#   two firmware images are cross-compiled with Debian's gcc-arm-none-eabi and newlib:
#     target_m4f.elf  Cortex-M4F, hard FP (fpv4-sp-d16): float and Q31   (QEMU mps2-an386)
#     target_m0.elf   Cortex-M0, no FPU: Q31                              (QEMU microbit)
#     target_m0plus.elf  the same for Cortex-M0+ (-mcpu=cortex-m0plus), run on the microbit's M0
#   the tests target_qemu_m4f / target_qemu_m0 run them (run_qemu.sh) and pass when every
#   output equals the host's, float bit for bit and Q31 exactly;
#   bench_m4f.elf / bench_m0.elf (bench_main.cpp) are what scripts/qemu_figures.sh counts
#   instructions in; target_qemu_bench_* run them to their end.
# Both sides compile with -ffp-contract=off: the M4F has a fused multiply-add (vfma.f32) that
# gcc would otherwise contract a * b + c into (one rounding instead of two), and the host
# (x86-64 without -mfma has none) would then differ in the last bit.
add_executable(target_record_vectors record_vectors.cpp)
target_link_libraries(target_record_vectors PRIVATE twodof twodof_cli_lib)
target_compile_options(target_record_vectors PRIVATE -ffp-contract=off)

set(TWODOF_TARGET_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(TWODOF_TARGET_CTLS pid2 rst swpi smith smith1)
set(_gen_files ${TWODOF_TARGET_GEN}/target_cases.hpp ${TWODOF_TARGET_GEN}/vectors.hpp)
foreach(ctl IN LISTS TWODOF_TARGET_CTLS)
  foreach(ty f64 f32 q31)
    list(APPEND _gen_files ${TWODOF_TARGET_GEN}/${ctl}_${ty}.c ${TWODOF_TARGET_GEN}/${ctl}_${ty}.h)
  endforeach()
endforeach()
add_custom_command(OUTPUT ${_gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${TWODOF_TARGET_GEN}
  COMMAND target_record_vectors ${PROJECT_SOURCE_DIR} ${TWODOF_TARGET_GEN}
  DEPENDS target_record_vectors ${PROJECT_SOURCE_DIR}/examples/001_rst_worked_example.toml
          ${PROJECT_SOURCE_DIR}/examples/001_smith.toml
          ${PROJECT_SOURCE_DIR}/examples/004_pmsm_speed.toml
  COMMENT "Recording the host runtime's samples for the Cortex-M images")

add_custom_target(target_vectors ALL DEPENDS ${_gen_files})
# What the recording claims to exercise (limits reached, loops settled, all three bands of the
# switching PI) is checked by the recorder itself; as a test too:
add_test(NAME target_recorded_loops
         COMMAND target_record_vectors ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/recheck)

# The generated C held to stricter flags (issue 15 sec. 1), every controller in every type,
# with the host's C compiler (and below with the cross compilers: int and long differ).
set(TWODOF_C99_STRICT "-std=c99 -O2 -Wall -Wextra -Wconversion -Wdouble-promotion -pedantic -Werror")
set(_gen_c)
foreach(ctl IN LISTS TWODOF_TARGET_CTLS)
  foreach(ty f64 f32 q31)
    list(APPEND _gen_c ${TWODOF_TARGET_GEN}/${ctl}_${ty}.c)
  endforeach()
endforeach()
add_test(NAME target_c99_strict_host
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/compile_each.sh ${CMAKE_C_COMPILER} "${TWODOF_C99_STRICT}" ${_gen_c})

# ... and against cppcheck's MISRA C:2012 addon (Debian's cppcheck 2.10): every rule it
# reports must be a listed deviation (misra_deviations.txt; docs/runtime.md says which rules
# the generated C keeps).
find_program(TWODOF_CPPCHECK cppcheck)
find_program(TWODOF_PYTHON3 python3 HINTS /usr/bin NO_DEFAULT_PATH)
find_program(TWODOF_PYTHON3 python3)
find_file(TWODOF_MISRA_PY misra.py PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cppcheck/addons
          /usr/lib/cppcheck/addons /usr/share/cppcheck/addons NO_DEFAULT_PATH)
# (float and Q31: the double code is the float code with another type, and the addon costs
# about a second per file)
set(_gen_c_misra ${_gen_c})
list(FILTER _gen_c_misra EXCLUDE REGEX "_f64\\.c$")
if(TWODOF_CPPCHECK AND TWODOF_PYTHON3 AND TWODOF_MISRA_PY)
  add_test(NAME target_c99_misra
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/misra_check.sh ${TWODOF_CPPCHECK} ${TWODOF_PYTHON3}
                   ${CMAKE_CURRENT_SOURCE_DIR}/misra_deviations.txt ${_gen_c_misra})
else()
  add_test(NAME target_c99_misra COMMAND ${CMAKE_COMMAND} -E echo
           "cppcheck (with its MISRA addon) or python3 missing: run scripts/setup.sh")
  set_tests_properties(target_c99_misra PROPERTIES WILL_FAIL TRUE)
endif()

find_program(TWODOF_ARM_CC arm-none-eabi-gcc)
find_program(TWODOF_ARM_CXX arm-none-eabi-g++)
find_program(TWODOF_ARM_SIZE arm-none-eabi-size)
find_program(TWODOF_QEMU_ARM qemu-system-arm)
if(NOT (TWODOF_ARM_CC AND TWODOF_ARM_CXX AND TWODOF_QEMU_ARM))
  # a missing tool is a failing test, not a skipped check
  add_test(NAME target_tools COMMAND ${CMAKE_COMMAND} -E echo
           "gcc-arm-none-eabi, libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-newlib or qemu-system-arm missing: run scripts/setup.sh")
  set_tests_properties(target_tools PROPERTIES WILL_FAIL TRUE)
  return()
endif()

# The compile flags of each image (also those of docs/benchmarks.md's figures).
set(TWODOF_ARM_COMMON -O2 -ffp-contract=off -ffunction-sections -fdata-sections -fstack-usage
                      -Wall -Wextra -Werror)
set(TWODOF_ARM_FLAGS_m4f -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
set(TWODOF_ARM_FLAGS_m0 -mcpu=cortex-m0 -mthumb -mfloat-abi=soft)
# Cortex-M0+: the same ARMv6-M instruction set (QEMU 7.2 has no M0+ model; the image runs on
# the microbit's M0, which rejects any instruction outside ARMv6-M)
set(TWODOF_ARM_FLAGS_m0plus -mcpu=cortex-m0plus -mthumb -mfloat-abi=soft)
set(TWODOF_ARM_CFLAGS -std=c99 -pedantic)
set(TWODOF_ARM_STARTUP_CFLAGS -std=c99)  # the vector table casts the stack address
set(TWODOF_ARM_CXXFLAGS -std=c++17 -fno-exceptions -fno-rtti -fno-threadsafe-statics
                        -fno-use-cxa-atexit -Wpedantic)
set(TWODOF_ARM_LD_m4f mps2_an386.ld)
set(TWODOF_ARM_LD_m0 microbit.ld)
set(TWODOF_ARM_LD_m0plus microbit.ld)
set(TWODOF_QEMU_MACHINE_m4f mps2-an386)
set(TWODOF_QEMU_MACHINE_m0 microbit)
set(TWODOF_QEMU_MACHINE_m0plus microbit)
file(GLOB _runtime_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/twodof/runtime/*.hpp)

set(_images)
foreach(img m4f m0 m0plus)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/${img})
  set(_arch ${TWODOF_ARM_FLAGS_${img}})
  string(REPLACE ";" " " _arch_flags "${_arch}")
  set(_types q31)
  set(_defs -DTWODOF_TARGET_FLOAT=0)
  if(img STREQUAL "m4f")
    set(_types f32 q31)
    set(_defs -DTWODOF_TARGET_FLOAT=1)
  endif()
  set(_objs)
  # the generated C, one object per controller (their sizes are the per-controller figures)
  foreach(ctl IN LISTS TWODOF_TARGET_CTLS)
    foreach(ty IN LISTS _types)
      set(_o ${_dir}/${ctl}_${ty}.o)
      add_custom_command(OUTPUT ${_o}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${_dir}
        COMMAND ${TWODOF_ARM_CC} ${_arch} ${TWODOF_ARM_COMMON} ${TWODOF_ARM_CFLAGS}
                -c ${TWODOF_TARGET_GEN}/${ctl}_${ty}.c -o ${_o}
        DEPENDS ${TWODOF_TARGET_GEN}/${ctl}_${ty}.c ${TWODOF_TARGET_GEN}/${ctl}_${ty}.h
        WORKING_DIRECTORY ${_dir} VERBATIM)
      list(APPEND _objs ${_o})
    endforeach()
  endforeach()
  set(_o ${_dir}/startup.o)
  add_custom_command(OUTPUT ${_o}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_dir}
    COMMAND ${TWODOF_ARM_CC} ${_arch} ${TWODOF_ARM_COMMON} ${TWODOF_ARM_STARTUP_CFLAGS}
            -c ${CMAKE_CURRENT_SOURCE_DIR}/startup.c -o ${_o}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/startup.c ${CMAKE_CURRENT_SOURCE_DIR}/semihost.h
    WORKING_DIRECTORY ${_dir} VERBATIM)
  list(APPEND _objs ${_o})
  # the check (target_main.cpp) and the instruction-count bench (bench_main.cpp, run by
  # scripts/qemu_figures.sh) share the objects of the generated C and the start-up
  set(_mains target bench)
  if(img STREQUAL "m0plus")
    set(_mains target)  # the M0 figures and the M0 strict-flag test stand for it
  endif()
  foreach(main IN LISTS _mains)
    set(_o ${_dir}/${main}_main.o)
    add_custom_command(OUTPUT ${_o}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${_dir}
      COMMAND ${TWODOF_ARM_CXX} ${_arch} ${TWODOF_ARM_COMMON} ${TWODOF_ARM_CXXFLAGS} ${_defs}
              -I${PROJECT_SOURCE_DIR}/include -I${TWODOF_TARGET_GEN} -I${CMAKE_CURRENT_SOURCE_DIR}
              -c ${CMAKE_CURRENT_SOURCE_DIR}/${main}_main.cpp -o ${_o}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${main}_main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/semihost.h
              ${_runtime_headers} ${_gen_files}
      WORKING_DIRECTORY ${_dir} VERBATIM)
    set(_elf ${CMAKE_CURRENT_BINARY_DIR}/${main}_${img}.elf)
    add_custom_command(OUTPUT ${_elf}
      COMMAND ${TWODOF_ARM_CXX} ${_arch} -nostartfiles -L${CMAKE_CURRENT_SOURCE_DIR}
              -T ${TWODOF_ARM_LD_${img}} -Wl,--gc-sections --specs=nano.specs --specs=nosys.specs
              ${_objs} ${_o} -lm -o ${_elf}
      DEPENDS ${_objs} ${_o} ${CMAKE_CURRENT_SOURCE_DIR}/${TWODOF_ARM_LD_${img}}
              ${CMAKE_CURRENT_SOURCE_DIR}/sections.ld
      VERBATIM)
    list(APPEND _images ${_elf})
  endforeach()
  add_test(NAME target_qemu_${img}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.sh ${TWODOF_QEMU_ARM}
                   ${TWODOF_QEMU_MACHINE_${img}} ${CMAKE_CURRENT_BINARY_DIR}/target_${img}.elf)
  set_tests_properties(target_qemu_${img} PROPERTIES TIMEOUT 90)
  if(NOT img STREQUAL "m0plus")
    # the bench image runs to its end (its counts: scripts/qemu_figures.sh)
    add_test(NAME target_qemu_bench_${img}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.sh ${TWODOF_QEMU_ARM}
                     ${TWODOF_QEMU_MACHINE_${img}} ${CMAKE_CURRENT_BINARY_DIR}/bench_${img}.elf "bench: done")
    set_tests_properties(target_qemu_bench_${img} PROPERTIES TIMEOUT 90)
    add_test(NAME target_c99_strict_${img}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/compile_each.sh ${TWODOF_ARM_CC}
                     "${_arch_flags} ${TWODOF_C99_STRICT}" ${_gen_c})
  endif()
endforeach()
add_custom_target(target_images ALL DEPENDS ${_images})

# What a sampling loop links of each generated controller: no function beyond its own and
# memcpy/memset/__aeabi_lmul (no soft double or float, division, libm, printf or heap), and
# its code within the bounds of code_size_bounds.txt (the Q31 regression of session 3: the
# emitter had moved every gain's shift to run time, 668 -> 5304 B for the Q31 Pid2)
add_test(NAME target_generated_code_size
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/code_size_check.sh ${TWODOF_TARGET_GEN}
                 ${CMAKE_CURRENT_SOURCE_DIR}/code_size_bounds.txt)

# The toolchain files of cmake/ for users' projects, checked on a small one (toolchain_app):
# configured, built, and its object's build attributes inspected (toolchain_check.sh).
foreach(tc "m4f;arm-cortex-m4f.cmake;v7E-M;fp;" "m0;arm-cortex-m0.cmake;v6S-M;nofp;"
           "m0plus;arm-cortex-m0.cmake;v6S-M;nofp;-DTWODOF_ARM_CPU=cortex-m0plus")
  list(GET tc 0 _name)
  list(GET tc 1 _file)
  list(GET tc 2 _arch)
  list(GET tc 3 _fp)
  list(GET tc 4 _extra)
  add_test(NAME target_toolchain_${_name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/toolchain_check.sh ${CMAKE_COMMAND} ${CMAKE_GENERATOR}
                   ${PROJECT_SOURCE_DIR}/cmake/${_file} ${CMAKE_CURRENT_BINARY_DIR}/toolchain_${_name}
                   ${PROJECT_SOURCE_DIR}/include ${_arch} ${_fp} ${_extra})
endforeach()
