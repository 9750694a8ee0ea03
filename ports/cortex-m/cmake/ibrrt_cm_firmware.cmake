# ibrrt_cm_firmware(TARGET [FLASH size] [RAM size] [STACK size] [INTEGER_PRINTF])
#
# Makes an executable a firmware image for the board the port was configured for: links
# ibrrt::cortex_m_board (startup, clock, console, assert sink, the linker script, the port's
# flags, and lib), names it TARGET.elf, writes TARGET.map next to it and prints the memory use.
#   FLASH, RAM      the linker script's region lengths (for example 64K, 160K), so an image over
#                   its budget does not link; default: the board's 4 MiB each
#   STACK           the main stack's size (default 8K)
#   INTEGER_PRINTF  picolibc's integer-only printf and scanf (no %f; smaller)
# Included by ports/cortex-m/CMakeLists.txt and by the installed package's
# ibrrt_cortex_mConfig.cmake.
function(ibrrt_cm_firmware target)
  cmake_parse_arguments(A "INTEGER_PRINTF" "FLASH;RAM;STACK" "" ${ARGN})
  target_link_libraries(${target} PRIVATE ibrrt::cortex_m_board)
  set_target_properties(${target} PROPERTIES SUFFIX .elf)
  target_link_options(${target} PRIVATE -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map
                      -Wl,--print-memory-usage)
  foreach(region FLASH RAM STACK)
    if(A_${region})
      string(TOLOWER ${region} symbol)
      target_link_options(${target} PRIVATE -Wl,--defsym=__${symbol}_size=${A_${region}})
    endif()
  endforeach()
  if(A_INTEGER_PRINTF)
    target_link_options(${target} PRIVATE -DPICOLIBC_INTEGER_PRINTF_SCANF)
  endif()
  get_target_property(script ibrrt::cortex_m_board IBRRT_CM_LINKER_SCRIPT)
  if(script)
    set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${script})
  endif()
endfunction()
