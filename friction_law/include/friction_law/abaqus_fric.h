/* Declarations of the Abaqus entry points FRIC, FRIC_COEF and VFRICTION of libstatic_friction.so,
 * Linux (gfortran) naming, for C and C++ callers (tests, benchmarks, solvers that call them
 * directly). The argument lists and what is read and written: friction_law/interfaces/abaqus_*.cpp,
 * docs/plugin-guide.md.
 * All arguments by reference; the three CHARACTER*80 names add their hidden lengths at the end. */
#ifndef FRICTION_LAW_ABAQUS_FRIC_H
#define FRICTION_LAW_ABAQUS_FRIC_H

#include "friction_law/friction_law.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

FRICTION_LAW_API void fric_(int* lm, double* tau, double* ddtddg, double* ddtddp, double* dslip, double* sed,
                            double* sfd, double* ddtddt, double* pnewdt, double* statev, const double* dgam,
                            const double* taulm, const double* press, const double* dpress, const double* ddpddh,
                            const double* slip, const int* kstep, const int* kinc, const double* time,
                            const double* dtime, const int* noel, const char* ciname, const char* slname,
                            const char* msname, const int* npt, const int* node, const int* npatch,
                            const double* coords, const double* rcoord, const double* drot, const double* temp,
                            const double* predef, const int* nfdir, const int* mcrd, const int* npred,
                            const int* nstatv, const double* chrlngth, const double* props, const int* nprops,
                            size_t ciname_len, size_t slname_len, size_t msname_len);

/* FRIC_COEF (Abaqus/Standard and Explicit) and VFRICTION (Abaqus/Explicit), same conventions:
 * friction_law/interfaces/abaqus_fric_coef.cpp and abaqus_vfriction.cpp. */
FRICTION_LAW_API void fric_coef_(double* fcoef, double* fcoef_deriv, const int* nblock, const int* nprops,
                                 const int* ntemp, const int* nfields, const int* jflags, const double* rdata,
                                 const char* surfint, const char* surfslv, const char* surfmst, const double* props,
                                 const double* sliprate, const double* pressure, const double* tempavg,
                                 const double* fieldavg, size_t surfint_len, size_t surfslv_len, size_t surfmst_len);

FRICTION_LAW_API void vfriction_(double* ftangential, double* state, const int* nblock, const int* nblockanal,
                                 const int* nblockedge, const int* nnodstate, const int* nnodslv, const int* nnodmst,
                                 const int* nfricdir, const int* ndir, const int* nstates, const int* nprops,
                                 const int* ntemp, const int* nfields, const int* jflags, const double* rdata,
                                 const char* surfint, const char* surfslv, const char* surfmst, const int* jconslvuid,
                                 const int* jconmstuid, const double* props, const double* dslipfric,
                                 const double* fstickforce, const double* ftangprev, const double* fnormal,
                                 const double* areacont, const double* dircosn, const double* dircossl,
                                 const double* shapeslv, const double* shapemst, const double* coordslv,
                                 const double* coordmst, const double* velslv, const double* velmst,
                                 const double* tempslv, const double* tempmst, const double* fieldslv,
                                 const double* fieldmst, size_t surfint_len, size_t surfslv_len, size_t surfmst_len);

#ifdef __cplusplus
}
#endif

#endif
