/* A test-only stand-in for Windows' bcryptprimitives.dll, which wine 8.0 lacks. Rust's std (since
 * 1.78) imports ProcessPrng from it for its random seeds (HashMap keys); real Windows 10 and later
 * have it. This one forwards to RtlGenRandom (advapi32's SystemFunction036), which wine has.
 * tests/python/test_win64.py builds it with MinGW and puts it in the test's wine prefix only: it
 * is never part of an FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, n)) {
            return FALSE;
        }
        data += n;
        length -= n;
    }
    return TRUE;
}
