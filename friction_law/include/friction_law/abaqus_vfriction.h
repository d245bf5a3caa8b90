/* Declaration of the Abaqus/Explicit VFRICTION entry point of libstatic_friction.so, Linux
 * (gfortran) naming, for C and C++ callers (tests, benchmarks). The argument list and what is read
 * and written: friction_law/interfaces/abaqus_vfriction.cpp, docs/plugin-guide.md. All arguments
 * by reference; the three CHARACTER*80 surface names add their hidden lengths at the end. */
#ifndef FRICTION_LAW_ABAQUS_VFRICTION_H
#define FRICTION_LAW_ABAQUS_VFRICTION_H

#include "friction_law/friction_law.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

FRICTION_LAW_API void vfriction_(
    double* ftangential, double* state, const int* nblock, const int* nblockanal, const int* nblockedge,
    const int* nnodstate, const int* nnodslv, const int* nnodmst, const int* nfricdir, const int* ndir,
    const int* nstates, const int* nprops, const int* ntemp, const int* nfields, const int* jflags,
    const double* rdata, const char* surfint, const char* surfslv, const char* surfmst, const int* jconslvuid,
    const int* jconmstuid, const double* props, const double* dslipfric, const double* fstickforce,
    const double* ftangprev, const double* fnormal, const double* areacont, const double* dircosn,
    const double* dircossl, const double* shapeslv, const double* shapemst, const double* coordslv,
    const double* coordmst, const double* velslv, const double* velmst, const double* tempslv,
    const double* tempmst, const double* fieldslv, const double* fieldmst, size_t surfint_len,
    size_t surfslv_len, size_t surfmst_len);

#ifdef __cplusplus
}
#endif

#endif
