C     A site's user subroutine file, built the way an Abaqus site links
C     against the installed plugin:
C       gfortran -shared -fPIC user.f -L<prefix>/lib -lstatic_friction
C     It defines no FRIC itself: SITEFR calls FRIC of libstatic_friction
C     twice from a virgin state (NFDIR = 1), a stick increment DGSTK and
C     a slip increment DGSLP at pressure P, PROPS = (R_a, E, clamp), and
C     returns the stick stiffness DDTDDG and the slip traction TAU.
      SUBROUTINE SITEFR(P, RA, EM, DGSTK, DGSLP, STIFF, TSLIP, NLM)
      IMPLICIT REAL*8(A-H,O-Z)
      DIMENSION PROPS(3)
      PROPS(1) = RA
      PROPS(2) = EM
      PROPS(3) = 0.0D0
      CALL ONEFR(P, DGSTK, PROPS, LM1, TSTICK, STIFF)
      CALL ONEFR(P, DGSLP, PROPS, LM2, TSLIP, SSLIP)
      NLM = LM1 + LM2
      RETURN
      END
C
C     One FRIC call with the argument list of Abaqus/Standard, from a
C     virgin state: LM = 0 on success, -1 if FRIC asked for a cut-back.
      SUBROUTINE ONEFR(PRESS, DG, PROPS, LM, T, STIFF)
      IMPLICIT REAL*8(A-H,O-Z)
      CHARACTER*80 CINAME, SLNAME, MSNAME
      DIMENSION TAU(1), DDTDDG(1), DDTDDP(1), DSLIP(1), DDTDDT(1)
      DIMENSION STATEV(4), DGAM(1), TAULM(1), SLIP(1), TIME(2)
      DIMENSION COORDS(3), RCOORD(3), DROT(2,2), TEMP(2), PREDEF(2,1)
      DIMENSION PROPS(3)
      CINAME = 'SITE-RUBBER-METAL'
      SLNAME = 'PAD'
      MSNAME = 'BLANK'
      DO 10 I = 1, 4
         STATEV(I) = 0.0D0
   10 CONTINUE
      DGAM(1) = DG
      LM = 0
      PNEWDT = 1.0D0
      SED = 0.0D0
      SFD = 0.0D0
      DPRESS = 0.0D0
      DDPDDH = 0.0D0
      DTIME = 1.0D0
      CHRLNG = 1.0D-3
      CALL FRIC(LM, TAU, DDTDDG, DDTDDP, DSLIP, SED, SFD, DDTDDT,
     1          PNEWDT, STATEV, DGAM, TAULM, PRESS, DPRESS, DDPDDH,
     2          SLIP, 1, 1, TIME, DTIME, 1, CINAME, SLNAME, MSNAME,
     3          1, 1, 1, COORDS, RCOORD, DROT, TEMP, PREDEF, 1, 3, 1, 4,
     4          CHRLNG, PROPS, 3)
      IF (PNEWDT .LT. 1.0D0) LM = -1
      T = TAU(1)
      STIFF = DDTDDG(1)
      RETURN
      END
