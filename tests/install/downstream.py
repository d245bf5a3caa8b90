"""Downstream checks of an installed static_friction, using nothing but the prefix (CTest runs each
step as one test, tests/install/CMakeLists.txt):

  install BUILD PREFIX                    cmake --install into PREFIX.staged, then moved to PREFIX
                                          (so every later step also checks that the tree relocates)
  files PREFIX BUILD SOURCE CC CXX        the expected files exist, the library has its soname and
                                          links, every installed header compiles alone and includes
                                          only installed headers, nothing refers to BUILD or SOURCE
  cmake PREFIX WORK CXX                   the find_package consumer (C API and C++ runtime)
  pkgconfig PREFIX WORK CC                a C11 program built through pkg-config
  fortran PREFIX WORK CC FC               a fixed-form user.f built as an Abaqus site does, called
                                          from a dlopen host
  deb BUILD WORK CC                       the Debian packages by CPack: names, declared dependencies,
                                          contents; the C program built against the unpacked package
Every consumer's numbers are compared with `static-friction eval --json` of the prefix, exactly."""
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
LAW = "deladi2006_Fs_pn_Ra.json"
R_A, E = 4.5e-7, 13.58e6
PRESSURES = [1e3, 2.5e4, 1e5, 3.7e5, 1e6, 2e6]  # the last one lies outside the box: clamped
LIBDIR = os.environ.get("INSTALL_LIBDIR", "lib")  # CMAKE_INSTALL_LIBDIR of the build


def run(args, env=None, cwd=None):
    result = subprocess.run([str(a) for a in args], capture_output=True, text=True, env=env, cwd=cwd)
    if result.returncode != 0:
        sys.exit(f"FAILED ({result.returncode}): {' '.join(map(str, args))}\n{result.stdout}{result.stderr}")
    return result.stdout


def fail(message):
    sys.exit("FAILED: " + message)


def cli_eval(prefix, p):
    return json.loads(run([os.path.join(prefix, "bin", "static-friction"), "eval", "--law",
                           os.path.join(prefix, "share", "static_friction", "laws", LAW),
                           "--p", repr(p), "--Ra", repr(R_A), "--E", repr(E), "--json"]))


def compare_with_cli(prefix, output, who):
    rows = [line.split() for line in output.splitlines()]
    if len(rows) != len(PRESSURES):
        fail(f"{who} printed {len(rows)} rows for {len(PRESSURES)} pressures:\n{output}")
    for p, row in zip(PRESSURES, rows):
        expected = cli_eval(prefix, p)
        for name, text in zip(("mu_s", "tau_s", "delta_l"), row):
            if float(text) != expected[name]:
                fail(f"{who}: {name} at p = {p} Pa is {text}, static-friction eval gives {expected[name]!r}")
    print(f"{who}: {len(rows)} points equal to static-friction eval bit for bit")


def libdir(prefix):
    return os.path.join(prefix, LIBDIR)


def install(build, prefix):
    staged = prefix + ".staged"
    for d in (prefix, staged):
        shutil.rmtree(d, ignore_errors=True)
    run(["cmake", "--install", build, "--prefix", staged])
    os.rename(staged, prefix)
    print(f"installed into {staged}, moved to {prefix}")


EXPECTED_FILES = [f.replace("lib/", LIBDIR + "/", 1) if f.startswith("lib/") else f for f in [
    "lib/libstatic_friction.so", "lib/libstatic_friction.so.2", "lib/libstatic_friction_runtime.a",
    "include/friction_law/friction_law.h", "include/friction_law/abaqus_fric.h",
    "include/friction_law/runtime/law.hpp", "include/friction_law/runtime/stick_slip.hpp",
    "lib/cmake/static_friction/static_frictionConfig.cmake",
    "lib/cmake/static_friction/static_frictionConfigVersion.cmake",
    "lib/cmake/static_friction/static_frictionTargets.cmake", "lib/pkgconfig/static_friction.pc",
    "bin/static-friction", "bin/friction-law",
    "share/static_friction/python/pyproject.toml", "share/static_friction/python/setup.py",
    "share/static_friction/python/static_friction/__init__.py",
    "share/static_friction/python/examples/plot_mu_s.py",
    "share/doc/static_friction/README.md", "share/doc/static_friction/LICENSE",
    "share/doc/static_friction/plugin-guide.md", "share/doc/static_friction/law-file.md",
]]


def check_files(prefix, build, source, cc, cxx):
    laws = sorted(f for f in os.listdir(os.path.join(source, "friction_law", "laws")) if f.endswith(".json"))
    missing = [f for f in EXPECTED_FILES + [f"share/static_friction/laws/{law}" for law in laws]
               if not os.path.lexists(os.path.join(prefix, f))]
    if missing:
        fail("not installed: " + ", ".join(missing))
    library = os.path.join(libdir(prefix), "libstatic_friction.so.2")
    if not os.path.islink(os.path.join(libdir(prefix), "libstatic_friction.so")) or not os.path.islink(library):
        fail("libstatic_friction.so and .so.2 must be links to the versioned file")
    if "(SONAME)             Library soname: [libstatic_friction.so.2]" not in run(["readelf", "-d", library]):
        fail("the soname of the installed library is not libstatic_friction.so.2")
    headers = []
    for root, _, files in os.walk(os.path.join(prefix, "include")):
        headers += [os.path.join(root, f) for f in files]
    for header in headers:
        compilers = [(cc, ["-std=c11", "-x", "c"]), (cxx, ["-std=c++20", "-x", "c++"])] if header.endswith(".h") \
            else [(cxx, ["-std=c++20", "-x", "c++"])]
        for compiler, flags in compilers:
            deps = run([compiler, *flags, "-M", "-I", os.path.join(prefix, "include"), header])
            for dep in deps.replace("\\\n", " ").split()[1:]:
                if "friction_law" in dep and not os.path.realpath(dep).startswith(os.path.realpath(prefix) + os.sep):
                    fail(f"{header} includes {dep}, which is not an installed header")
    for root, _, files in os.walk(prefix):
        for f in files:
            path = os.path.join(root, f)
            if os.path.islink(path):
                continue
            with open(path, "rb") as handle:
                data = handle.read()
            for tree in (build, source):
                if os.fsencode(os.path.realpath(tree)) in data or os.fsencode(tree) in data:
                    fail(f"{path} refers to {tree}: the installed tree would not relocate")
    print(f"{len(EXPECTED_FILES) + len(laws)} expected files present, {len(headers)} headers self-contained, "
          "no reference to the build or source tree")


def consumer_cmake(prefix, work, cxx):
    shutil.rmtree(work, ignore_errors=True)
    run(["cmake", "-S", os.path.join(HERE, "cxx_consumer"), "-B", work, f"-DCMAKE_PREFIX_PATH={prefix}",
         f"-DCMAKE_CXX_COMPILER={cxx}", "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF", "-DCMAKE_BUILD_TYPE=Release"])
    run(["cmake", "--build", work])
    refused = subprocess.run(["cmake", "-S", os.path.join(HERE, "cxx_consumer"), "-B", work + ".v1",
                              f"-DCMAKE_PREFIX_PATH={prefix}", "-DREQUIRED_VERSION=1.0",
                              "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF"], capture_output=True, text=True)
    if refused.returncode == 0 or "compatible with requested version" not in refused.stderr:
        fail("find_package(static_friction 1.0) must be refused by version 0.1 (SameMajorVersion)\n" + refused.stderr)
    shutil.rmtree(work + ".v1", ignore_errors=True)
    print("find_package(static_friction 1.0) refused: SameMajorVersion")
    for exe in ("capi_consumer", "runtime_consumer"):
        compare_with_cli(prefix, run([os.path.join(work, exe), LAW, repr(R_A), repr(E), *map(repr, PRESSURES)]),
                         f"find_package {exe}")


def consumer_pkgconfig(prefix, work, cc):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    env = dict(os.environ, PKG_CONFIG_PATH=os.path.join(libdir(prefix), "pkgconfig"))
    flags = run(["pkg-config", "--cflags", "--libs", "static_friction"], env=env).split()
    lib = run(["pkg-config", "--variable=libdir", "static_friction"], env=env).strip()
    laws = run(["pkg-config", "--variable=lawsdir", "static_friction"], env=env).strip()
    exe = os.path.join(work, "c_consumer")
    run([cc, "-std=c11", "-Wall", "-Wextra", "-Wpedantic", "-Werror", os.path.join(HERE, "c_consumer.c"),
         *flags, f"-Wl,-rpath,{lib}", "-o", exe])
    compare_with_cli(prefix, run([exe, os.path.join(laws, LAW), repr(R_A), repr(E), *map(repr, PRESSURES)]),
                     "pkg-config C program")


def consumer_fortran(prefix, work, cc, fc):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    user = os.path.join(work, "libuser.so")
    run([fc, "-shared", "-fPIC", os.path.join(HERE, "fortran", "user.f"), "-L", libdir(prefix), "-lstatic_friction",
         f"-Wl,-rpath,{libdir(prefix)}", "-o", user])
    host = os.path.join(work, "abaqus_host")
    run([cc, "-std=c11", os.path.join(HERE, "fortran", "abaqus_host.c"), "-ldl", "-o", host])
    env = dict(os.environ, FRICTION_LAW_FILE=os.path.join(prefix, "share", "static_friction", "laws", LAW))
    for p in PRESSURES[:-1]:
        expected = cli_eval(prefix, p)
        tau_s, delta_l = expected["tau_s"], expected["delta_l"]
        out = run([host, user, repr(p), repr(R_A), repr(E), repr(0.25 * delta_l), repr(4.0 * delta_l)], env=env)
        stiffness, slip_traction = map(float, out.split())
        if stiffness != tau_s / delta_l or slip_traction != tau_s:
            fail(f"FRIC at p = {p}: stiffness {stiffness!r} (eval: {tau_s / delta_l!r}), "
                 f"slip traction {slip_traction!r} (eval: tau_s = {tau_s!r})")
    print(f"Fortran user library: FRIC stick stiffness tau_s/delta_l and slip traction tau_s at "
          f"{len(PRESSURES) - 1} pressures equal to static-friction eval bit for bit")


PLUGIN_DEPENDENCIES = {"libc6", "libstdc++6", "libgcc-s1"}
DEB_FILES = ["./usr/lib/libstatic_friction.so.2", "./usr/include/friction_law/friction_law.h",
             "./usr/lib/cmake/static_friction/static_frictionConfig.cmake", "./usr/lib/pkgconfig/static_friction.pc",
             f"./usr/share/static_friction/laws/{LAW}", "./usr/share/static_friction/python/setup.py",
             "./usr/share/doc/static-friction/copyright"]


def debian_packages(build, work, cc):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run(["cpack", "--config", os.path.join(build, "CPackConfig.cmake"), "-G", "DEB", "-B", work])
    debs = {run(["dpkg-deb", "-f", os.path.join(work, f), "Package"]).strip(): os.path.join(work, f)
            for f in os.listdir(work) if f.endswith(".deb")}
    if set(debs) != {"static-friction", "static-friction-cli"}:
        fail(f"packages built: {sorted(debs)}, expected static-friction and static-friction-cli")
    depends = run(["dpkg-deb", "-f", debs["static-friction"], "Depends"])
    names = {d.split("(")[0].strip() for d in depends.split(",")}
    if names != PLUGIN_DEPENDENCIES:
        fail(f"static-friction depends on {depends.strip()}; expected exactly {sorted(PLUGIN_DEPENDENCIES)}")
    cli_depends = run(["dpkg-deb", "-f", debs["static-friction-cli"], "Depends"])
    for needed in ("static-friction (=", "libgsl", "libfftw3"):
        if needed not in cli_depends:
            fail(f"static-friction-cli depends on {cli_depends.strip()}: {needed} missing")
    contents = run(["dpkg-deb", "-c", debs["static-friction"]])
    listed = {line.split()[5] for line in contents.splitlines()}
    missing = [f for f in DEB_FILES if f not in listed]
    if missing:
        fail("missing from static-friction: " + ", ".join(missing))
    root = os.path.join(work, "root")
    run(["dpkg-deb", "-x", debs["static-friction"], root])
    usr = os.path.join(root, "usr")
    exe = os.path.join(work, "c_consumer")
    run([cc, "-std=c11", os.path.join(HERE, "c_consumer.c"), "-I", os.path.join(usr, "include"),
         "-L", os.path.join(usr, "lib"), "-lstatic_friction", f"-Wl,-rpath,{os.path.join(usr, 'lib')}", "-o", exe])
    out = run([exe, os.path.join(usr, "share", "static_friction", "laws", LAW), repr(R_A), repr(E), "1e5"])
    print(f"static-friction Depends: {depends.strip()}")
    print(f"static-friction-cli Depends: {cli_depends.strip()}")
    print(f"the unpacked library loads and evaluates: {out.strip()}")


if __name__ == "__main__":
    step, args = sys.argv[1], sys.argv[2:]
    {"install": install, "files": check_files, "cmake": consumer_cmake, "pkgconfig": consumer_pkgconfig,
     "fortran": consumer_fortran, "deb": debian_packages}[step](*args)
