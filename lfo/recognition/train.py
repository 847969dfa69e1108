"""Training the grasp-type CNN with the paper's recipe.

Adam; random horizontal reflection and translation; a random hue/saturation/value shift
of every training image every epoch; early stopping once validation accuracy has not
improved for ``patience`` epochs, keeping the best weights. Deterministic for a seed and
a thread count. Images are decoded once into memory (uint8), so epochs cost only the CNN.
"""

from __future__ import annotations

import copy
import time
from dataclasses import asdict, dataclass

import numpy as np

from lfo.recognition import distributed
from lfo.recognition.network import IMAGENET_MEAN, IMAGENET_STD, build_network, freeze_all_but_head
from lfo.recognition.recognizer import Recognizer
from lfo_base.errors import InputError


@dataclass(frozen=True)
class TrainConfig:
    backbone: str = "resnet18"
    input_size: int = 128
    epochs: int = 30
    patience: int = 3
    batch_size: int = 32
    lr: float = 1e-3
    seed: int = 0
    threads: int | None = None
    freeze_backbone: bool = False
    weights: str | None = None
    init: str | None = None  # a checkpoint to fine-tune: its network, classes, input size and prior
    flip: bool = True
    translate: float = 10 / 256  # fraction of the image size, as the sample code
    hue: float = 0.05  # max shift, fraction of the hue circle
    saturation: float = 0.3  # max relative change
    value: float = 0.3  # max relative change
    augment: str = "paper"  # "strong": also crops, TrivialAugment, JPEG, grayscale, blur and noise;
    # "randconv": also random convolutions (see augment)


@dataclass(frozen=True)
class ImageSet:
    """Decoded images (N, S, S, 3) uint8 with integer labels (N,) into ``classes``."""

    images: np.ndarray
    labels: np.ndarray
    skipped: tuple[tuple[str, str], ...] = ()


def load_set(items, classes: tuple[str, ...], size: int, progress: bool = True, label: str = "load") -> ImageSet:
    """Decode labelled images; unreadable files are skipped and listed, never fatal."""
    from tqdm import tqdm

    from lfo.recognition.images import load_image
    from lfo_base.errors import LfoError

    index = {g: i for i, g in enumerate(classes)}
    images, labels, skipped = [], [], []
    for item in tqdm(items, desc=label, unit="img", disable=not progress, dynamic_ncols=True):
        if item.grasp not in index:
            skipped.append((str(item.path), f"grasp type {item.grasp} is not a class of the model"))
            continue
        try:
            images.append(load_image(item.path, size, item.hand_box))
        except LfoError as err:
            skipped.append((str(item.path), str(err)))
            continue
        labels.append(index[item.grasp])
    if not images:
        return ImageSet(np.zeros((0, size, size, 3), np.uint8), np.zeros(0, np.int64), tuple(skipped))
    return ImageSet(np.stack(images), np.asarray(labels, np.int64), tuple(skipped))


def _rgb_to_hsv(x):
    import torch

    r, g, b = x.unbind(1)
    v, _ = x.max(1)
    c = v - x.min(1).values
    s = torch.where(v > 0, c / v.clamp_min(1e-8), torch.zeros_like(v))
    cz = c.clamp_min(1e-8)
    h = torch.where(v == r, ((g - b) / cz) % 6, torch.where(v == g, (b - r) / cz + 2, (r - g) / cz + 4))
    h = torch.where(c > 0, h / 6, torch.zeros_like(h))
    return torch.stack([h, s, v], 1)


def _hsv_to_rgb(x):
    import torch

    h, s, v = x.unbind(1)
    i = torch.floor(h * 6)
    f = h * 6 - i
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    i = i.long() % 6
    choices = [torch.stack(c, 1) for c in ((v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q))]
    out = torch.zeros_like(x)
    for k, rgb in enumerate(choices):
        out = torch.where((i == k).unsqueeze(1), rgb, out)
    return out


def augment(x, config: TrainConfig, generator):
    """Randomly reflect, translate and HSV-shift a float batch (N, 3, H, W) in [0, 1] (the
    paper's augmentation); with ``config.augment == "strong"`` then also, per image, what a
    model must ignore to transfer from renders to photos (:func:`_strong`); with
    ``"randconv"`` a random restyling of half the images that keeps their shapes
    (:func:`random_convolution`)."""
    import torch
    import torch.nn.functional as F

    n = x.shape[0]
    if config.flip:
        flip = torch.rand(n, generator=generator) < 0.5
        x = torch.where(flip.view(-1, 1, 1, 1), x.flip(-1), x)
    if config.translate > 0:
        shift = (torch.rand(n, 2, generator=generator) * 2 - 1) * config.translate * 2  # grid units span 2
        theta = torch.zeros(n, 2, 3)
        theta[:, 0, 0] = theta[:, 1, 1] = 1
        theta[:, :, 2] = shift
        grid = F.affine_grid(theta, list(x.shape), align_corners=False)
        x = F.grid_sample(x, grid, mode="bilinear", padding_mode="border", align_corners=False)
    if config.hue or config.saturation or config.value:
        hsv = _rgb_to_hsv(x)
        u = torch.rand(n, 3, generator=generator) * 2 - 1
        hsv[:, 0] = (hsv[:, 0] + (u[:, 0] * config.hue).view(-1, 1, 1)) % 1.0
        hsv[:, 1] = (hsv[:, 1] * (1 + u[:, 1] * config.saturation).view(-1, 1, 1)).clamp(0, 1)
        hsv[:, 2] = (hsv[:, 2] * (1 + u[:, 2] * config.value).view(-1, 1, 1)).clamp(0, 1)
        x = _hsv_to_rgb(hsv)
    if config.augment == "strong":
        x = _strong(x, generator)
    elif config.augment == "randconv":
        x = random_convolution(x, generator)
    return x


RANDCONV_KERNELS = (1, 3, 5, 7)  # px: the sizes a random convolution draws from (Xu et al. 2021)


def random_convolution(x, generator, p: float = 0.5):
    """RandConv (Xu et al. 2021, "Robust and generalizable visual representation learning via
    random convolutions"): each image of a float batch (N, 3, H, W) in [0, 1], with
    probability ``p``, filtered by a 3 -> 3 convolution with a fresh random kernel (size drawn
    from :data:`RANDCONV_KERNELS`, weights normal with variance 1 / fan-in), each output
    channel rescaled to the image's overall mean and spread (so colours are scrambled, not
    kept), and blended with the image by a uniform random weight. Textures and colours
    change; edges and silhouettes, what a grasp is read from, stay."""
    import math

    import torch
    import torch.nn.functional as F

    n, channels, height, width = x.shape
    chosen = torch.nonzero(torch.rand(n, generator=generator) < p).flatten()
    if not len(chosen):
        return x
    sizes = torch.tensor(RANDCONV_KERNELS)[torch.randint(0, len(RANDCONV_KERNELS), (len(chosen),), generator=generator)]
    out = x.clone()
    for k in sizes.unique().tolist():
        index = chosen[sizes == k]
        m, images = len(index), x[index]
        weight = torch.randn(m * channels, channels, k, k, generator=generator) / math.sqrt(channels * k * k)
        padded = F.pad(images.reshape(1, m * channels, height, width), (k // 2,) * 4, mode="reflect")  # no dark frame
        styled = F.conv2d(padded, weight, groups=m)
        styled = styled.reshape(m, channels, height, width)
        styled = (styled - styled.mean((2, 3), keepdim=True)) / styled.std((2, 3), keepdim=True).clamp_min(1e-6)
        styled = styled * images.std((1, 2, 3), keepdim=True) + images.mean((1, 2, 3), keepdim=True)
        blend = torch.rand(m, 1, 1, 1, generator=generator)
        out[index] = (blend * images + (1 - blend) * styled).clamp(0.0, 1.0)
    return out


def _strong(x, generator):
    """torchvision v2 per image: a random resized crop (60-100 % of the area), TrivialAugment
    (Müller and Hutter 2021), grayscale (p 0.1), a Gaussian blur (p 0.3); then JPEG
    compression by PIL (quality 30-90, p 0.3) and sensor noise (sigma up to 0.04).
    torchvision draws from torch's global generator, seeded by :func:`train`."""
    import torch
    from torchvision.transforms import v2

    size = x.shape[-1]
    geometry_and_colour = v2.Compose(
        [
            v2.RandomResizedCrop(size, scale=(0.6, 1.0), antialias=True),
            v2.ToDtype(torch.uint8, scale=True),
            v2.TrivialAugmentWide(),
            v2.ToDtype(torch.float32, scale=True),
            v2.RandomGrayscale(p=0.1),
            v2.RandomApply([v2.GaussianBlur(5, sigma=(0.1, 2.0))], p=0.3),
        ]
    )
    out = torch.stack([geometry_and_colour(image) for image in x])
    draws = torch.rand(len(x), 2, generator=generator)
    for i in torch.nonzero(draws[:, 0] < 0.3).flatten().tolist():
        out[i] = _jpeg(out[i], quality=int(30 + 60 * draws[i, 1]))
    sigma = torch.rand(len(x), 1, 1, 1, generator=generator) * 0.04
    return (out + sigma * torch.randn(out.shape, generator=generator)).clamp(0.0, 1.0)


def _jpeg(image, quality: int):
    """A (3, H, W) float image in [0, 1] through PIL's JPEG encoder and decoder at ``quality``."""
    import io

    import torch
    from PIL import Image

    pixels = (image.permute(1, 2, 0).clamp(0, 1) * 255).round().byte().numpy()
    buffer = io.BytesIO()
    Image.fromarray(pixels).save(buffer, format="JPEG", quality=quality)
    decoded = np.asarray(Image.open(io.BytesIO(buffer.getvalue())).convert("RGB"), dtype=np.float32) / 255.0
    return torch.from_numpy(decoded).permute(2, 0, 1)




def accuracy(recognizer: Recognizer, data: ImageSet) -> float:
    if len(data.labels) == 0:
        return float("nan")
    return float(np.mean(recognizer.probabilities(data.images).argmax(1) == data.labels))


def train(
    train_set: ImageSet,
    valid_set: ImageSet,
    classes: tuple[str, ...],
    grasp_prior: dict[str, float],
    config: TrainConfig,
    progress: bool = True,
    init: Recognizer | None = None,
) -> Recognizer:
    """Train a recognizer; returns it with the best-validation weights and its metrics. With
    ``init`` its network is fine-tuned (its classes and input size are kept; its calibration,
    no longer true of the new weights, is dropped)."""
    import torch
    from tqdm import tqdm

    if len(train_set.labels) == 0:
        raise InputError("no training images")
    if len(set(train_set.labels.tolist())) < 2:
        raise InputError("training needs images of at least two grasp types")
    world = distributed.current_world()
    device = distributed.start(world)
    progress = progress and world.main
    if config.threads:
        torch.set_num_threads(config.threads)
    torch.manual_seed(config.seed + world.rank)
    generator = torch.Generator().manual_seed(config.seed)  # the epochs' order: the same in every process
    # augmentation draws: one stream alone (the single-process recipe), one per process under torchrun
    draws = generator if not world.distributed else torch.Generator().manual_seed(config.seed + 7919 * (world.rank + 1))
    if init is not None:
        network = init.network
        for param in network.parameters():
            param.requires_grad = True
        if config.freeze_backbone:
            freeze_all_but_head(network)
        recognizer = Recognizer(
            network, init.classes, init.input_size, init.backbone, init.mean, init.std, dict(init.grasp_prior)
        )
    else:
        network = build_network(
            config.backbone, len(classes), weights=config.weights, freeze_backbone=config.freeze_backbone
        ).to(memory_format=torch.channels_last)
        recognizer = Recognizer(
            network, tuple(classes), config.input_size, config.backbone, IMAGENET_MEAN, IMAGENET_STD, dict(grasp_prior)
        )
    if device is not None:
        network.to(device)
    model = network
    if world.distributed:  # averages the gradients; rank 0's weights are everyone's at the start
        from torch.nn.parallel import DistributedDataParallel

        model = DistributedDataParallel(network)
    params = [p for p in network.parameters() if p.requires_grad]
    optimiser = torch.optim.Adam(params, lr=config.lr)
    images = torch.from_numpy(train_set.images)
    labels = torch.from_numpy(train_set.labels)
    mean = torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1)
    std = torch.tensor(IMAGENET_STD).view(1, 3, 1, 1)
    best_acc, best_state, best_epoch, stale, history = -1.0, None, 0, 0, []
    start = time.perf_counter()
    for epoch in range(1, config.epochs + 1):
        network.train()
        if config.freeze_backbone:  # keep the frozen backbone's batch statistics
            for module in network.modules():
                if isinstance(module, torch.nn.BatchNorm2d):
                    module.eval()
        order = torch.randperm(len(labels), generator=generator)[world.rank :: world.size]
        total_loss, correct, seen = 0.0, 0, 0
        batches = range(0, len(order), config.batch_size)
        bar = tqdm(
            batches,
            desc=f"epoch {epoch}/{config.epochs}",
            unit="batch",
            disable=not progress,
            dynamic_ncols=True,
            leave=False,
        )
        for b in bar:
            idx = order[b : b + config.batch_size]
            x = images[idx].permute(0, 3, 1, 2).float().div_(255.0)
            x = augment(x, config, draws)
            x = ((x - mean) / std).contiguous(memory_format=torch.channels_last)
            y = labels[idx]
            if device is not None:
                x, y = x.to(device), y.to(device)
            optimiser.zero_grad()
            logits = model(x)
            loss = torch.nn.functional.cross_entropy(logits, y)
            loss.backward()
            optimiser.step()
            total_loss += float(loss.detach()) * len(y)
            correct += int((logits.argmax(1) == y).sum())
            seen += len(y)
            bar.set_postfix(loss=f"{total_loss / seen:.3f}", acc=f"{correct / seen:.3f}")
        bar.close()
        total_loss, correct, seen = distributed.summed([total_loss, correct, seen], world)
        valid_acc = distributed.from_main(accuracy(recognizer, valid_set) if world.main else 0.0, world)
        history.append(
            {"epoch": epoch, "loss": total_loss / seen, "train_accuracy": correct / seen, "valid_accuracy": valid_acc}
        )
        if progress:
            print(
                f"epoch {epoch}: loss {total_loss / seen:.4f}, train accuracy {correct / seen:.3f}, "
                f"valid accuracy {valid_acc:.3f}",
                flush=True,
            )
        score = valid_acc if valid_acc == valid_acc else correct / seen
        if score > best_acc:
            best_acc, best_state, best_epoch, stale = score, copy.deepcopy(network.state_dict()), epoch, 0
        else:
            stale += 1
            if stale >= config.patience:
                break
    network.load_state_dict(best_state)
    network.to("cpu").eval()
    distributed.finish(world)
    recognizer.recipe = {"optimiser": "Adam", **asdict(config)}
    if world.distributed:
        recognizer.recipe["processes"] = world.size  # each took batch_size images per step
    recognizer.metrics = {
        "valid_accuracy": best_acc,
        "best_epoch": best_epoch,
        "epochs_run": len(history),
        "train_seconds": round(time.perf_counter() - start, 1),
        "n_train": int(len(train_set.labels)),
        "n_valid": int(len(valid_set.labels)),
        "threads": torch.get_num_threads(),
        "processes": world.size,
        "history": history,
    }
    return recognizer


def train_on_dataset(
    dataset, config: TrainConfig, *, per_type: int | None = None, progress: bool = True, label: str = ""
) -> tuple[Recognizer, list[tuple[str, str]]]:
    """Train on a labelled dataset (manifest or folders; a list of them: their images together):
    its train/valid split (or a seeded hold-out), at most ``per_type`` training images per
    grasp type. Returns the recognizer and the files that could not be read."""
    from grasp_map.taxonomy import default_taxonomy
    from lfo.datasets import scan_dataset
    from lfo.recognition.data import classes_of, per_type_subset, prior_of, train_valid

    tax = default_taxonomy()
    datasets = list(dataset) if isinstance(dataset, (list, tuple)) else [dataset]
    dataset = ", ".join(str(d) for d in datasets)
    items = [item for d in datasets for item in scan_dataset(d, tax).items]
    train_items, valid_items = train_valid(items, seed=config.seed)
    if per_type is not None:
        train_items = per_type_subset(train_items, per_type, seed=config.seed)
    if not train_items:
        raise InputError(f"{dataset}: no training images (only a test split?); give images of the train split or none")
    init = Recognizer.load(config.init, runtime="torch") if config.init else None
    classes = init.classes if init else classes_of(train_items, tax)
    size = init.input_size if init else config.input_size
    prefix = f"{label} " if label else ""
    shown = progress and distributed.current_world().main
    train_set = load_set(train_items, classes, size, shown, f"load {prefix}train")
    valid_set = load_set(valid_items, classes, size, shown, f"load {prefix}valid")
    recognizer = train(train_set, valid_set, classes, prior_of(train_items, classes), config, progress, init)
    skipped = list(train_set.skipped + valid_set.skipped)
    recognizer.metrics["dataset"] = str(dataset)
    recognizer.metrics["skipped"] = len(skipped)
    return recognizer, skipped
