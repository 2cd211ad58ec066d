"""What other packages may import from the memory service: the Corrective Memory store."""

from services.memory.store import CorrectiveMemory, MemoryParseError

__all__ = ["CorrectiveMemory", "MemoryParseError"]
