# Writes OUTPUT, the list of the shared libraries MODULE loads, one path a line, in the reverse
# of the order the dynamic loader loads them (breadth first from the module, as ldd prints
# it), so that most come after the libraries they need. The image module's loader opens them
# in this order before the module (io/image_module.cpp says why). The build runs it after
# linking the module:  cmake -DMODULE=<file> -DOUTPUT=<file> -P list_dependencies.cmake
# Where ldd fails the list is empty, and the module loads as any library does.
execute_process(COMMAND ldd "${MODULE}" OUTPUT_VARIABLE listing RESULT_VARIABLE status
    ERROR_QUIET)
set(leaves_first "")
if(status EQUAL 0)
    # Lines "libz.so.1 => /lib/x86_64-linux-gnu/libz.so.1 (0x...)"; the vDSO and the dynamic
    # loader itself have no "=>".
    string(REGEX MATCHALL "=> /[^ \t\n]+" found "${listing}")
    foreach(entry IN LISTS found)
        string(SUBSTRING "${entry}" 3 -1 path)
        list(PREPEND leaves_first "${path}")
    endforeach()
endif()
list(JOIN leaves_first "\n" text)
file(WRITE "${OUTPUT}" "${text}\n")
