/* ibrrt.h on its own, as C99 (tests/c_api.cmake compiles it with -std=c99 -pedantic -Werror). */
#include "ibrrt/ibrrt.h"

int ibrrt_header_c99_probe(void);
int ibrrt_header_c99_probe(void) { return (int)sizeof(ibrrt_params) + (int)IBRRT_OK; }
