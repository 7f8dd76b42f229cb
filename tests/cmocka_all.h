/* CMocka needs these before its own header, from C and C++ alike. */
#ifndef COIL_TESTS_CMOCKA_ALL_H
#define COIL_TESTS_CMOCKA_ALL_H
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#endif
