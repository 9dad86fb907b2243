"""PYNQ 2.4's API over the stereo-vp platform: the board's own Python scripts, unmodified.

    python3 -m stereo_vp.pynq --board-root BOARD --out OUT script.py     # `import pynq` is this module
    # or in a notebook:
    from stereo_vp import pynq
    overlay = pynq.Overlay("/path/design_1.bit")     # reads design_1.hwh beside it, elaborates the SoC
    sgm = overlay.SGM_GreyCost_0
    sgm.register_map.CTRL.AP_START = 1               # a read-modify-write over M_AXI_GP0

As PYNQ 2.4 does it (Xilinx/PYNQ v2.4: pl.py, overlay.py, registers.py, mmio.py, xlnk.py;
v2.5 buffer.py for `allocate`): `Overlay(bitfile)` needs the .bit (IOError) and the .hwh beside
it; `ip_dict` lists the .hwh's address map in its order; `overlay.<ip>` is a DefaultIP with
`read`/`write` (int or bytes) and a `register_map` built from the .hwh's REGISTER/FIELD nodes
(reading a field reads the whole register, writing one is a read-modify-write; CTRL's AP_DONE is
clear-on-read as in the hardware); `MMIO`; `Xlnk` (`cma_alloc` returns a cffi pointer into
the simulated DDR); `allocate` / `PynqBuffer`.

The platform is elaborated from the .hwh by stereo-vp's importer, in a child process whose CPU is
this program (the remote CPU port, models/cpu/remote_port.h): every register access costs the
PS's `ps.gp_read_ns` / `ps.gp_write_ns` of simulated time; Python's own computing costs none.
Buffers are the simulated DDR itself (shared memory, never copied): the IPs read what the
program wrote, at their simulated time.

Differences from a board, all deliberate: no root permission is needed; caches are coherent
(flush/invalidate do nothing, as for non-cacheable CMA buffers); IPs of the .hwh that the
platform has no model of are inert ap_ctrl_hs register blocks (ap_idle set, ap_start ignored),
named in a warning; one Overlay per process.
"""

import functools
import numbers
import os
import re
import struct
import sys
import textwrap
import warnings
import xml.etree.ElementTree as ElementTree

import numpy as np

from . import _port
from ._port import AxiError, PlatformError, Stalled, TimeLimit

__all__ = ["Overlay", "DefaultIP", "MMIO", "Xlnk", "ContiguousArray", "allocate", "PynqBuffer", "Register",
           "RegisterMap", "Bitstream", "PL", "configure", "session", "AxiError", "PlatformError", "TimeLimit"]

__version__ = "2.4"  # the PYNQ API this module provides

GP_BASE, GP_END = 0x40000000, 0xC0000000  # M_AXI_GP0 and GP1
DDR_BYTES = _port.DDR_BYTES
# Contiguous (CMA) memory: 128 MiB, as PYNQ images for the Zynq-7020 boards reserve, placed here
# at 0x18000000 (the stereo-vp firmware's buffers start at 0x10000000).
CMA_BASE, CMA_BYTES = 0x18000000, 128 << 20

# ------------------------------------------------------------------ the session (one platform)


class _Options:
    def __init__(self):
        self.exe = None
        self.sets = []
        self.profile = None
        self.report = None
        self.vcd = None
        self.timeline = None
        self.max_sim_s = 0
        self.missing_ip = "error"  # or "stub"
        self.path_map = None  # callable: a script's path -> the host path to read


_options = _Options()
_session = None
_pre_ps = [0]  # simulated time slept before any platform ran (time.sleep before the Overlay)


def configure(*, exe=None, set=None, profile=None, report=None, vcd=None, timeline=None, max_sim_s=None,
              missing_ip=None, path_map=None):
    """Options for the platform the next Overlay elaborates (python3 -m stereo_vp.pynq sets them from its
    command line): set = {"sgm.p1": 4} or ["sgm.p1=4"], profile = "board", report/vcd/timeline = files,
    max_sim_s = simulated seconds the program may run, missing_ip = "error" (PYNQ's) or "stub"."""
    if _session is not None:
        raise RuntimeError("stereo_vp.pynq.configure: the platform is already running (configure before Overlay)")
    if exe is not None:
        _options.exe = exe
    if set is not None:
        items = set.items() if isinstance(set, dict) else [tuple(s.split("=", 1)) for s in set]
        for kv in items:
            if len(kv) != 2 or not kv[0]:
                raise ValueError("configure: set entries are KEY=VALUE, got %r" % (kv,))
        _options.sets = ["%s=%s" % (k, v) for k, v in items]
    if profile is not None:
        _options.profile = profile
    if report is not None:
        _options.report = report
    if vcd is not None:
        _options.vcd = vcd
    if timeline is not None:
        _options.timeline = timeline
    if max_sim_s is not None:
        if not isinstance(max_sim_s, numbers.Real) or not 0 <= max_sim_s <= 1e6:
            raise ValueError("configure: max_sim_s must be a number of seconds in [0, 1e6]")
        _options.max_sim_s = max_sim_s
    if missing_ip is not None:
        if missing_ip not in ("error", "stub"):
            raise ValueError("configure: missing_ip is 'error' or 'stub'")
        _options.missing_ip = missing_ip
    if path_map is not None:
        _options.path_map = path_map


def _host_path(path):
    return _options.path_map(path) if _options.path_map else path


class _Session:
    """The platform child for one .hwh, the simulated time before it started, the CMA pool."""

    def __init__(self, hwh_path, exe):
        args = ["--platform", hwh_path, "--quiet", "--json"]
        if _options.profile:
            args += ["--profile", _options.profile]
        for kv in _options.sets:
            args += ["--set", kv]
        if _options.max_sim_s:
            args += ["--max-sim-s", repr(float(_options.max_sim_s))]
        self.out_dir = None
        if _options.report:
            import tempfile
            self.out_dir = tempfile.mkdtemp(prefix="svp-pynq-run-")
            os.rmdir(self.out_dir)  # the run creates it
            args += ["--out", self.out_dir]
        if _options.vcd:
            args += ["--vcd", _options.vcd]
        if _options.timeline:
            args += ["--timeline", _options.timeline]
        self.hwh_path = hwh_path
        self.port = _port.Port(exe, args)
        import json
        info = json.loads(self.port.info) if self.port.info else {}
        self.instances = info.get("instances", [])
        self.modelled = {int(i["base"]): i["name"] for i in self.instances}
        self.gp_read_ps = int(round(float(info.get("gp_read_ns", 200)) * 1000))
        self.gp_write_ps = int(round(float(info.get("gp_write_ns", 60)) * 1000))
        self.pre_ps = _pre_ps[0]  # simulated time the program slept before the platform started
        self.cma = _Cma(self)
        self.report = None
        self.finished = False

    def now_s(self):
        return (self.pre_ps + self.port.now_ps()) * 1e-12

    def finish(self, status=0):
        """Quits the program's run: the child completes the simulation and writes its report."""
        if self.finished:
            return self.report
        self.finished = True
        try:
            try:
                out = self.port.quit(status)
            finally:
                # the platform's warnings (buffer hazards, ...) reach the user's stderr
                lines = [l for l in self.port.child_stderr().splitlines() if l.strip() and l != self.port.error_line]
                if lines:
                    sys.stderr.write("\n".join(lines) + "\n")
            import json
            self.report = json.loads(out) if out and out.strip() else None
            if _options.report and self.report is not None:
                _write_report(_options.report, self.report, self.out_dir)
        finally:
            self.port.close()
        return self.report


def _write_report(path, report, out_dir):
    import json
    import shutil
    trace = os.path.join(out_dir, "register_trace.txt") if out_dir else None
    stem = os.path.splitext(path)[0]
    if trace and os.path.exists(trace):
        report["register_trace_file"] = os.path.basename(stem + "_register_trace.txt")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(report, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)
    if trace and os.path.exists(trace):
        shutil.copyfile(trace, stem + "_register_trace.txt")
    if out_dir:
        shutil.rmtree(out_dir, ignore_errors=True)


def session():
    """The running platform (after an Overlay), or None."""
    return _session


def _need_session(what):
    if _session is None or _session.finished:
        raise RuntimeError("stereo_vp.pynq: %s needs the platform: load an Overlay first (the platform is "
                           "elaborated from its .hwh)" % what)
    return _session


def _executable():
    if _options.exe:
        return _options.exe
    from .. import executable
    return executable()


# ------------------------------------------------------------------ .hwh -> ip_dict (PYNQ's shape)

def _string2int(a):
    return int(a, 16 if a.startswith("0x") else 10)


def _prop(node, name):
    p = node.find("./PROPERTY[@NAME='%s']" % name)
    if p is None or p.get("VALUE") is None:
        raise ValueError("missing PROPERTY %s" % name)
    return p.get("VALUE")


def parse_hwh(hwh_path):
    """The ip_dict of a .hwh as PYNQ 2.4 builds it: the IPs the PS's M_AXI_GP masters address, in the
    file's order, with fullpath, type (VLNV), phys_addr, addr_range, parameters, registers."""
    try:
        root = ElementTree.parse(hwh_path).getroot()
    except (ElementTree.ParseError, OSError) as e:
        raise ValueError("%s: not a readable .hwh (%s)" % (hwh_path, e)) from None
    modules = {m.get("INSTANCE"): m for m in root.iter("MODULE")}
    ps = [m for m in modules.values() if m.get("MODTYPE") in ("processing_system7", "zynq_ultra_ps_e")]
    if not ps:
        raise ValueError("%s: no Zynq PS (processing_system7) in the design" % hwh_path)
    ip_dict = {}
    for r in ps[0].iter("MEMRANGE"):
        inst = r.get("INSTANCE")
        if inst not in modules or r.get("MEMTYPE") != "REGISTER":
            continue
        m = modules[inst]
        name = m.get("FULLNAME", "/" + inst).lstrip("/")
        try:
            base, high = _string2int(r.get("BASEVALUE")), _string2int(r.get("HIGHVALUE"))
            registers = {}
            for reg in m.findall(".//REGISTERS/REGISTER[@NAME]"):
                fields = {}
                for fld in reg.findall("./FIELDS/FIELD[@NAME]"):
                    fields[fld.get("NAME")] = {
                        "bit_offset": _string2int(_prop(fld, "BIT_OFFSET")),
                        "bit_width": _string2int(_prop(fld, "BIT_WIDTH")),
                        "description": _prop(fld, "DESCRIPTION"),
                        "access": _prop(fld, "ACCESS")}
                registers[reg.get("NAME")] = {
                    "address_offset": _string2int(_prop(reg, "ADDRESS_OFFSET")),
                    "size": _string2int(_prop(reg, "SIZE")),
                    "access": _prop(reg, "ACCESS"),
                    "description": _prop(reg, "DESCRIPTION"),
                    "fields": fields}
        except (ValueError, TypeError, AttributeError) as e:
            raise ValueError("%s: %s: %s" % (hwh_path, inst, e)) from None
        if high < base:
            raise ValueError("%s: %s: HIGHVALUE below BASEVALUE" % (hwh_path, inst))
        ip_dict[name] = {
            "fullpath": name, "type": m.get("VLNV"), "state": None, "addr_range": high - base + 1,
            "phys_addr": base, "mem_id": r.get("SLAVEBUSINTERFACE"), "gpio": {}, "interrupts": {},
            "parameters": {p.get("NAME"): p.get("VALUE") for p in m.findall("./PARAMETERS/PARAMETER[@NAME]")},
            "registers": registers, "driver": DefaultIP}
    return ip_dict


# ------------------------------------------------------------------ registers (registers.py semantics)

def _safe_attrname(name):
    if name[0].isdigit():
        name = "r" + name
    return re.sub(r"[^a-zA-Z0-9_]", "_", name)


def _wrap_docstring(doc):
    return "\n".join("\n".join(textwrap.wrap(l, subsequent_indent="    ")) for l in (doc or "").split("\n") if l)


class Register:
    """One register of an IP. Every read of it or of one of its fields is one bus read of the whole
    register (so reading CTRL or its AP_DONE field clears ap_done, as on the board); setting a field
    is a read-modify-write. Slices are closed and MSB first: reg[31:13], reg[:], reg[3]."""

    def __init__(self, address, width=32, debug=False, buffer=None, mmio=None):
        if width not in (32, 64):
            raise ValueError("Supported register width is 32 or 64.")
        self.address = address
        self.width = width
        self.debug = debug
        self._mmio = mmio if mmio is not None else MMIO(address, width // 8)
        self._offset = address if mmio is not None else 0

    def _get(self):
        v = self._mmio.read(self._offset)
        if self.width == 64:
            v |= self._mmio.read(self._offset + 4) << 32
        return v

    def _put(self, v):
        self._mmio.write(self._offset, v & 0xFFFFFFFF)
        if self.width == 64:
            self._mmio.write(self._offset + 4, v >> 32)

    def _span(self, index):
        start, stop, step = index.start, index.stop, index.step
        if step is None or step == -1:
            start = self.width - 1 if start is None else start
            stop = 0 if stop is None else stop
        elif step == 1:
            start = 0 if start is None else start
            stop = self.width - 1 if stop is None else stop
        else:
            raise ValueError("Slicing step is not valid.")
        for e in (start, stop):
            if e not in range(self.width):
                raise ValueError("Slice endpoint {0} not in range 0 - {1}".format(e, self.width))
        return start, stop

    def __getitem__(self, index):
        curr = self._get()
        if isinstance(index, int):
            if index not in range(self.width):
                raise ValueError("Index {} out of range 0 - {}.".format(index, self.width))
            return (curr >> index) & 1
        if isinstance(index, slice):
            start, stop = self._span(index)
            if start >= stop:
                return (curr >> stop) & ((1 << (start - stop + 1)) - 1)
            width = stop - start + 1
            v = (curr >> start) & ((1 << width) - 1)
            return int("{:0{w}b}".format(v, w=width)[::-1], 2)
        raise ValueError("Index must be int or slice.")

    def __setitem__(self, index, value):
        if not isinstance(value, numbers.Integral):
            raise ValueError("Register values are integers, got {!r}".format(value))
        curr = self._get()
        if isinstance(index, int):
            if value not in (0, 1):
                raise ValueError("Value to be set should be either 0 or 1.")
            self._put((curr & ~(1 << index)) | (int(value) << index))
        elif isinstance(index, slice):
            start, stop = self._span(index)
            count = abs(start - stop) + 1
            if value not in range(1 << count):
                raise ValueError("Slicing range cannot represent value {}".format(value))
            shift = stop if start >= stop else start
            mask = ((1 << count) - 1) << shift
            self._put((curr & ~mask) | (int(value) << shift))
        else:
            raise ValueError("Index must be int or slice.")

    def _reordered_setitem(self, value, index):
        return self.__setitem__(index, value)

    def __str__(self):
        return hex(self._get())

    def __repr__(self):
        if getattr(self, "_fields", None):
            return "Register({})".format(", ".join("{}={}".format(k, getattr(self, k)) for k in self._fields))
        return "Register(value={})".format(self[:])

    def __int__(self):
        return self[:]

    def __index__(self):
        return self[:]

    @classmethod
    def create_subclass(cls, name, fields, doc=None):
        """A Register subclass with a property per field (the ip_dict's fields form)."""
        attrs, safe = {"_fields": {}}, {}
        attrs["_fields"] = safe
        if doc:
            attrs["__doc__"] = doc
        for k, v in fields.items():
            a = _safe_attrname(k)
            safe[a] = v
            lo = v["bit_offset"]
            index = slice(lo + v["bit_width"] - 1, lo, -1)
            getter = functools.partial(Register.__getitem__, index=index)
            if v["access"] == "read-only":
                attrs[a] = property(getter, doc=_wrap_docstring(v["description"]))
            else:
                attrs[a] = property(getter, functools.partial(Register._reordered_setitem, index=index),
                                    doc=_wrap_docstring(v["description"]))
        return type("Register" + _safe_attrname(name), (Register,), attrs)


class RegisterMap:
    """The named registers of an IP (a subclass per IP type, from its ip_dict entry)."""

    def __init__(self, mmio):
        if not hasattr(self, "_register_classes"):
            raise RuntimeError("Only subclasses of RegisterMap from create_subclass can be instantiated")
        self._instances = {}
        for k, (klass, offset, size) in self._register_classes.items():
            if size > 64:
                warnings.warn("Unsupported register size {} for register {}".format(size, k))
                continue
            self._instances[k] = klass(address=offset, width=32 if size <= 32 else 64, mmio=mmio)

    def _set_value(self, value, name):
        self._instances[name][:] = value

    def _get_value(self, name):
        return self._instances[name]

    def __repr__(self):
        return "RegisterMap {\n" + ",\n".join("  {} = {}".format(k, repr(v)) for k, v in self._instances.items()) + "\n}"

    @classmethod
    def create_subclass(cls, name, registers):
        attrs, classes = {}, {}
        for k, v in registers.items():
            a = _safe_attrname(k)
            doc = _wrap_docstring(v["description"])
            klass = Register.create_subclass(a, v["fields"], doc) if v.get("fields") else Register
            classes[a] = (klass, v["address_offset"], v["size"])
            getter = functools.partial(RegisterMap._get_value, name=a)
            if v["access"] == "read-only":
                attrs[a] = property(getter, doc=doc)
            else:
                attrs[a] = property(getter, functools.partial(RegisterMap._set_value, name=a), doc=doc)
        attrs["_register_classes"] = classes
        return type("RegisterMap" + _safe_attrname(name), (RegisterMap,), attrs)


# ------------------------------------------------------------------ MMIO (mmio.py semantics)

class _RegisterArray:
    """MMIO.array over register space: indexing reads or writes one 32-bit register over the bus."""

    def __init__(self, mmio):
        self._mmio = mmio

    def __len__(self):
        return self._mmio.length >> 2

    def __getitem__(self, i):
        return np.uint32(self._mmio.read(int(i) * 4))

    def __setitem__(self, i, v):
        self._mmio.write(int(i) * 4, int(v))


class MMIO:
    """Reads and writes of 32-bit words at base_addr + offset. In M_AXI_GP space each is one bus
    access of the simulated CPU; in DDR (0 .. 512 MiB) the words are the simulated DDR itself."""

    def __init__(self, base_addr, length=4, debug=False):
        if base_addr < 0 or length < 0:
            raise ValueError("Base address or length cannot be negative.")
        self.base_addr = base_addr
        self.length = length
        self.debug = debug
        self._stub = None
        s = _need_session("MMIO")
        self._port = s.port
        self._ddr = base_addr + length <= DDR_BYTES
        if self._ddr:
            self.array = np.frombuffer(s.port.ddr, np.uint32, length >> 2, base_addr) if length >= 4 else \
                np.zeros(0, np.uint32)
        else:
            self.array = _RegisterArray(self)

    def _check(self, offset, what):
        if not isinstance(offset, numbers.Integral):
            raise TypeError("MMIO offset must be an integer, got {}".format(type(offset).__name__))
        if offset < 0:
            raise ValueError("Offset cannot be negative.")
        if offset % 4:
            raise MemoryError("Unaligned {}: offset must be multiple of 4.".format(what))
        if offset + 4 > self.length:
            raise IndexError("index {} is out of bounds for axis 0 with size {} (offset 0x{:x} is outside the "
                             "0x{:x}-byte range at 0x{:08x})".format(offset >> 2, self.length >> 2, offset,
                                                                    self.length, self.base_addr))

    def read(self, offset=0, length=4):
        if length != 4:
            raise ValueError("MMIO currently only supports 4-byte reads.")
        self._check(offset, "read")
        if self._stub is not None:
            return self._stub.read(offset)
        if self._ddr:
            return int(self.array[offset >> 2])
        return self._port.read32(self.base_addr + offset)

    def write(self, offset, data):
        self._check(offset, "write")
        if type(data) is int:
            words = [data & 0xFFFFFFFF]
            if not 0 <= data <= 0xFFFFFFFF:
                # PYNQ stores np.uint32(data): numpy refuses values outside 32 bits
                raise OverflowError("Python int {} too large to convert to C unsigned long".format(data))
        elif type(data) is bytes:
            if len(data) % 4:
                raise MemoryError("Unaligned write: data length must be multiple of 4.")
            words = list(struct.unpack("<%dI" % (len(data) // 4), data))
            if offset + 4 * len(words) > self.length:
                raise IndexError("writing {} bytes at offset 0x{:x} passes the end of the 0x{:x}-byte range".format(
                    len(data), offset, self.length))
        else:
            raise ValueError("Data type must be int or bytes.")
        for i, w in enumerate(words):
            if self._stub is not None:
                self._stub.write(offset + 4 * i, w)
            elif self._ddr:
                self.array[(offset >> 2) + i] = w
            else:
                self._port.write32(self.base_addr + offset + 4 * i, w)


class _InertIp:
    """An IP of the .hwh the platform has no model of: an ap_ctrl_hs register block that never
    computes (ap_idle set; ap_start, the arguments and the interrupt registers hold what is written).
    Each access still costs the CPU's register time."""

    def __init__(self, session, description):
        self._s = session
        self._regs = {}

    def read(self, offset):
        self._s.port.sleep_ps(self._s.gp_read_ps)  # the platform's ps.gp_read_ns
        if offset == 0:
            return (self._regs.get(0, 0) & 0x81) | 0x4  # ap_start/auto_restart as written, ap_idle
        return self._regs.get(offset, 0)

    def write(self, offset, value):
        self._s.port.sleep_ps(self._s.gp_write_ps)  # ps.gp_write_ns
        self._regs[offset] = value


# ------------------------------------------------------------------ overlay (overlay.py semantics)

class Bitstream:
    def __init__(self, bitfile_name, partial=False):
        if not isinstance(bitfile_name, str):
            raise TypeError("Bitstream name has to be a string.")
        host = _host_path(bitfile_name)
        if not os.path.isfile(host):
            raise IOError("Bitstream file {} does not exist.".format(bitfile_name))
        self.bitfile_name = bitfile_name
        self.host_path = host
        self.partial = partial
        self.timestamp = ""


class DefaultIP:
    """Driver for an IP without a more specific one: read/write of its registers, register_map."""

    def __init__(self, description):
        self.mmio = MMIO(description["phys_addr"], description["addr_range"])
        if description.get("_inert"):
            self.mmio._stub = _InertIp(_session, description)
        self._interrupts = description.get("interrupts", {})
        self._gpio = description.get("gpio", {})
        self._registers = description.get("registers") or None
        self._register_name = description["fullpath"].rpartition("/")[2]

    @property
    def register_map(self):
        if not hasattr(self, "_register_map"):
            if self._registers:
                self._register_map = RegisterMap.create_subclass(self._register_name, self._registers)(self.mmio)
            else:
                raise AttributeError("register_map only available if the .hwh is provided")
        return self._register_map

    def read(self, offset=0):
        return self.mmio.read(offset)

    def write(self, offset, value):
        self.mmio.write(offset, value)


class Overlay(Bitstream):
    """A bitstream's design: its .hwh elaborated into the simulated SoC, its IPs as attributes."""

    def __init__(self, bitfile_name, download=True, ignore_version=False):
        global _session
        super().__init__(bitfile_name)
        hwh = os.path.splitext(self.host_path)[0] + ".hwh"
        if not os.path.exists(hwh):
            raise ValueError("Cannot find HWH or TCL file for {}.".format(bitfile_name) +
                             (" (stereo_vp.pynq reads the .hwh only)" if os.path.exists(
                                 os.path.splitext(self.host_path)[0] + ".tcl") else ""))
        self.ip_dict = parse_hwh(hwh)
        self.gpio_dict, self.interrupt_controllers, self.interrupt_pins, self.hierarchy_dict = {}, {}, {}, {}
        if _session is None or _session.finished:
            _session = _Session(os.path.abspath(hwh), _executable())
        elif os.path.abspath(hwh) != _session.hwh_path:
            raise RuntimeError("stereo_vp.pynq: one Overlay per run: the platform is {}, not {}".format(
                _session.hwh_path, hwh))
        # modelled: an instance of the platform at the IP's address, under its name (a platform may
        # put something else there, e.g. the VGA scanout in the first free slot)
        unmodelled = [n for n, d in self.ip_dict.items()
                      if _session.modelled.get(d["phys_addr"]) != n.rpartition("/")[2]]
        for n in unmodelled:
            self.ip_dict[n]["_inert"] = True
        if unmodelled:
            warnings.warn("stereo_vp.pynq: the platform has no model of {} ({}): inert ap_ctrl_hs register "
                          "blocks".format(", ".join(unmodelled),
                                          ", ".join(sorted({str(self.ip_dict[n]["type"]) for n in unmodelled}))),
                          stacklevel=2)
        self._ips = {}
        self.bitstream = self

    def __getattr__(self, key):
        if key.startswith("__") or key in ("ip_dict", "_ips"):
            raise AttributeError(key)
        if key in self.ip_dict:
            if key not in self._ips:
                self._ips[key] = self.ip_dict[key]["driver"](self.ip_dict[key])
            return self._ips[key]
        if _options.missing_ip == "stub":
            warnings.warn("stereo_vp.pynq: {} is not in the overlay's .hwh: an unmapped stub (--missing-ip stub)"
                          .format(key), stacklevel=2)
            stub = _MissingIp(key)
            setattr(self, key, stub)
            return stub
        raise AttributeError("Could not find IP or hierarchy {} in overlay".format(key))

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.ip_dict))

    def download(self, partial_bit=None):
        pass  # the platform is elaborated when the Overlay is made

    def is_loaded(self):
        return _session is not None and not _session.finished

    def reset(self):
        pass


class _MissingIp:
    """--missing-ip stub: an IP name the .hwh lacks; reads return 0, writes are dropped, nothing is mapped."""

    def __init__(self, name):
        self.name = name
        self.register_map = self

    def read(self, offset=0):
        return 0

    def write(self, offset, value):
        pass

    def __getattr__(self, key):
        if key.startswith("__"):
            raise AttributeError(key)
        return _MissingRegister()


class _MissingRegister(int):
    address = 0

    def __new__(cls):
        return int.__new__(cls, 0)

    def __getattr__(self, key):
        if key.startswith("__"):
            raise AttributeError(key)
        return 0


class _PLMeta(type):
    @property
    def ip_dict(cls):
        return {} if _session is None else parse_hwh(_session.hwh_path)

    @property
    def bitfile_name(cls):
        return None if _session is None else os.path.splitext(_session.hwh_path)[0] + ".bit"


class PL(metaclass=_PLMeta):
    """The programmable logic's state (PL.ip_dict, PL.bitfile_name)."""


# ------------------------------------------------------------------ contiguous memory (xlnk.py, buffer.py)

class _Cma:
    """First-fit allocator of the CMA pool, page-aligned."""

    def __init__(self, session):
        self.session = session
        self.blocks = {}  # phys -> length
        import cffi
        self.ffi = cffi.FFI()
        self.ddr_cdata = self.ffi.from_buffer("unsigned char[]", session.port.ddr)
        self.base_ptr = int(self.ffi.cast("uintptr_t", self.ddr_cdata))

    def alloc(self, length):
        if not isinstance(length, numbers.Integral) or length <= 0:
            raise ValueError("cma_alloc: length must be a positive number of bytes, got {!r}".format(length))
        size = (int(length) + 4095) & ~4095
        at = CMA_BASE
        for phys in sorted(self.blocks):
            if phys - at >= size:
                break
            at = max(at, phys + ((self.blocks[phys] + 4095) & ~4095))
        if at + size > CMA_BASE + CMA_BYTES:
            raise RuntimeError("Failed to allocate Memory!")
        self.blocks[at] = int(length)
        self.session.port.ddr[at:at + size] = bytes(size)  # CMA pages come zeroed
        return at

    def free(self, phys):
        self.blocks.pop(phys, None)

    def pointer(self, phys, data_type):
        return self.ffi.cast(data_type + "*", self.base_ptr + phys)

    def phys_of(self, ptr):
        addr = int(self.ffi.cast("uintptr_t", ptr))
        phys = addr - self.base_ptr
        if not 0 <= phys < DDR_BYTES:
            raise RuntimeError("Unknown buffer type: {} does not point into the simulated DDR".format(ptr))
        return phys

    def used(self):
        return sum(self.blocks.values())


class _Contiguous:
    """What PYNQ's contiguous arrays share: cache maintenance (a no-op: the simulated DDR has no CPU
    cache in front of it, the buffers are coherent) and `with` freeing the buffer."""

    def flush(self):
        pass

    def invalidate(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc_value, traceback):
        self.freebuffer()
        return 0


class ContiguousArray(_Contiguous, np.ndarray):
    """A numpy array in contiguous (CMA) memory: the simulated DDR at physical_address."""

    def __array_finalize__(self, obj):
        if obj is None:
            return
        self.pointer = getattr(obj, "pointer", None)
        self.return_to = None
        self.cacheable = getattr(obj, "cacheable", 0)
        self.allocator = getattr(obj, "allocator", None)
        base = getattr(obj, "physical_address", None)
        if base is not None and isinstance(obj, np.ndarray):
            self.physical_address = base + (self.ctypes.data - obj.ctypes.data)

    def freebuffer(self):
        if getattr(self, "pointer", None) and self.allocator is not None and getattr(self, "_owner", False):
            self.allocator.cma_free(self.pointer)
            self.pointer = 0

    def close(self):
        self.freebuffer()



class Xlnk:
    """CMA memory management (PYNQ 2.4's xlnk), in the simulated DDR."""

    def __init__(self):
        self._cma = _need_session("Xlnk").cma
        self.ffi = self._cma.ffi
        self.bufmap = {}

    def __check_buftype(self, buf):
        if "cdata" not in str(buf):
            raise RuntimeError("Unknown buffer type")

    def cma_alloc(self, length, cacheable=0, data_type="void"):
        if data_type != "void":
            try:
                length = self.ffi.sizeof(data_type) * length
            except self.ffi.error as e:
                raise ValueError("cma_alloc: data_type {!r} is not a C type ({})".format(data_type, e)) from None
        phys = self._cma.alloc(length)
        ptr = self._cma.pointer(phys, data_type)
        self.bufmap[ptr] = length
        return ptr

    def cma_get_buffer(self, buf, length):
        self.__check_buftype(buf)
        phys = self._cma.phys_of(buf)
        if phys + length > DDR_BYTES:
            raise ValueError("cma_get_buffer: {} bytes at 0x{:08x} pass the end of DDR".format(length, phys))
        return self.ffi.buffer(self.ffi.cast("unsigned char*", buf), length)

    def cma_array(self, shape, dtype=np.uint32, cacheable=0, pointer=None, cache=None):
        if isinstance(shape, numbers.Integral):
            shape = [shape]
        dtype = np.dtype(dtype)
        length = int(functools.reduce(lambda a, b: a * b, shape, 1)) * dtype.itemsize
        owner = pointer is None
        if owner:
            pointer = self.cma_alloc(length, cacheable=cacheable)
        buffer = self.cma_get_buffer(pointer, length)
        view = np.frombuffer(buffer, dtype=dtype).reshape(shape).view(ContiguousArray)
        view.allocator = self
        view.pointer = pointer
        view.physical_address = self.cma_get_phy_addr(pointer)
        view.cacheable = cacheable
        view.return_to = cache
        view._owner = owner
        return view

    def cma_get_phy_addr(self, buf_ptr):
        self.__check_buftype(buf_ptr)
        return self._cma.phys_of(buf_ptr)

    @staticmethod
    def cma_memcopy(dest, src, nbytes):
        _need_session("cma_memcopy").cma.ffi.memmove(dest, src, nbytes)

    @staticmethod
    def cma_cast(data, data_type="void"):
        return _need_session("cma_cast").cma.ffi.cast(data_type + "*", data)

    def cma_free(self, buf):
        self.bufmap.pop(buf, None)
        self.__check_buftype(buf)
        self._cma.free(self._cma.phys_of(buf))

    def cma_stats(self):
        return {"CMA Memory Available": CMA_BYTES - self._cma.used(),
                "CMA Memory Usage": sum(self.bufmap.values()),
                "Buffer Count": len(self.bufmap)}

    def xlnk_reset(self):
        for phys in list(self._cma.blocks):
            self._cma.free(phys)
        self.bufmap.clear()


class PynqBuffer(_Contiguous, np.ndarray):
    """A numpy array in contiguous memory (PYNQ 2.5's allocate): device_address = physical address."""

    def __array_finalize__(self, obj):
        if isinstance(obj, PynqBuffer) and getattr(obj, "device_address", None) is not None:
            self.device_address = obj.device_address + (self.ctypes.data - obj.ctypes.data)
            self.coherent = obj.coherent
            self._phys = None
        else:
            self.device_address = None
            self.coherent = None
            self._phys = None

    @property
    def physical_address(self):
        return self.device_address

    @property
    def cacheable(self):
        return not self.coherent

    def freebuffer(self):
        if getattr(self, "_phys", None) is not None and _session is not None and not _session.finished:
            _session.cma.free(self._phys)
            self._phys = None

    def close(self):
        pass  # as PYNQ 2.5: unused, for backwards compatibility



def allocate(shape, dtype="u4", target=None, **kwargs):
    """A contiguous buffer in the simulated DDR (PYNQ 2.5's pynq.allocate)."""
    s = _need_session("allocate")
    if isinstance(shape, numbers.Integral):
        shape = (shape,)
    dtype = np.dtype(dtype)
    n = int(functools.reduce(lambda a, b: a * b, shape, 1)) * dtype.itemsize
    phys = s.cma.alloc(max(n, 1))
    buf = np.frombuffer(s.port.ddr, dtype=dtype, count=n // dtype.itemsize, offset=phys).reshape(shape)
    view = buf.view(PynqBuffer)
    view.device_address = phys
    view.coherent = True
    view._phys = phys
    return view
