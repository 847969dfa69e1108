"""Training on several processes (``torchrun``): DistributedDataParallel, gloo on CPU, nccl on GPUs.

``torchrun --nproc-per-node N --no-python lfo train ...`` starts N copies of ``lfo train``;
torchrun's environment (``WORLD_SIZE``, ``RANK``, ``LOCAL_RANK``, ``MASTER_ADDR``) tells each
its place. Every process trains on its share of each epoch's images (the epoch's seeded
order, dealt out by rank), gradients are averaged across processes, and process 0 validates,
decides early stopping for all, and writes the checkpoint. Without torchrun nothing here
does anything and training is exactly the single-process recipe.
"""

from __future__ import annotations

import os
from dataclasses import dataclass


@dataclass(frozen=True)
class World:
    rank: int = 0
    size: int = 1
    local_rank: int = 0

    @property
    def main(self) -> bool:
        """Whether this process validates, prints and writes (rank 0)."""
        return self.rank == 0

    @property
    def distributed(self) -> bool:
        return self.size > 1


def current_world() -> World:
    """This process's place, from torchrun's environment (a single process without it)."""
    size = int(os.environ.get("WORLD_SIZE", "1"))
    if size <= 1:
        return World()
    return World(int(os.environ["RANK"]), size, int(os.environ.get("LOCAL_RANK", "0")))


def start(world: World) -> str | None:
    """Join the process group (once); the device to train on ("cpu" or "cuda:K"), or None alone."""
    if not world.distributed:
        return None
    import torch
    import torch.distributed as dist

    gpu = torch.cuda.is_available()
    if not dist.is_initialized():
        dist.init_process_group(backend="nccl" if gpu else "gloo")
    if gpu:
        torch.cuda.set_device(world.local_rank)
        return f"cuda:{world.local_rank}"
    return "cpu"


def summed(values: list[float], world: World) -> list[float]:
    """``values`` summed over every process (unchanged alone)."""
    if not world.distributed:
        return values
    import torch
    import torch.distributed as dist

    tensor = torch.tensor(values, dtype=torch.float64, device=_device())
    dist.all_reduce(tensor)
    return tensor.cpu().tolist()


def from_main(value: float, world: World) -> float:
    """Process 0's ``value``, on every process (so all take the same early-stopping decision)."""
    if not world.distributed:
        return value
    import torch
    import torch.distributed as dist

    tensor = torch.tensor([value], dtype=torch.float64, device=_device())
    dist.broadcast(tensor, src=0)
    return float(tensor.item())


def finish(world: World) -> None:
    if world.distributed:
        import torch.distributed as dist

        if dist.is_initialized():
            dist.destroy_process_group()


def _device() -> str:
    import torch.distributed as dist

    return "cuda" if dist.get_backend() == "nccl" else "cpu"  # nccl reduces only tensors on the GPU
