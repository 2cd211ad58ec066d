"""``python -m hardware``: the hardware cell driver (the bindings file's arms and cameras)."""

from hardware import cell_driver
from hardware.config import HardwareSettings
from services.bus import service_main

raise SystemExit(
    service_main("sim", HardwareSettings, cell_driver.HardwareCell, cell_driver.__doc__)
)
