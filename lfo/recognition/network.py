"""torchvision backbones with a classification head over the grasp types."""

from __future__ import annotations

from pathlib import Path

from lfo_base.errors import InputError, NotFoundError

BACKBONES = ("resnet18", "resnet50", "resnet101", "mobilenet_v3_small", "mobilenet_v3_large", "efficientnet_b0")
IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


def build_network(backbone: str, n_classes: int, *, weights: str | Path | None = None, freeze_backbone: bool = False):
    """A torchvision ``backbone`` whose last linear layer (:func:`head_name`) is a fresh one
    with ``n_classes`` outputs.

    ``weights`` is a local state-dict file for the backbone (for example ImageNet weights a
    user has on disk); its classification layer is ignored. Nothing is downloaded.
    With ``freeze_backbone`` only the head is trained (what the paper's sample code does).
    """
    import torch
    import torchvision

    if backbone not in BACKBONES:
        raise InputError(f"unknown backbone {backbone!r} (choose from {', '.join(BACKBONES)})")
    net = getattr(torchvision.models, backbone)(weights=None)
    for module in net.modules():
        if isinstance(module, torch.nn.BatchNorm2d):
            # MobileNetV3's 0.01, set for ImageNet's million images an epoch, leaves the running
            # statistics near their start for epochs on a few thousand: evaluation then answers
            # one class whatever the image (measured: benchmarks/transfer.py, validation 0.17)
            module.momentum = 0.1
    if weights is not None:
        path = Path(weights)
        if not path.is_file():
            raise NotFoundError(f"backbone weights {path}: file does not exist")
        try:
            state = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as err:  # torch raises many kinds for a bad file
            raise InputError(f"backbone weights {path}: not a torch state dict ({type(err).__name__})") from None
        state = state.get("state_dict", state) if isinstance(state, dict) else state
        head = head_name(net) + "."
        state = {k: v for k, v in state.items() if not k.startswith(head)}
        missing, unexpected = net.load_state_dict(state, strict=False)
        if unexpected or [m for m in missing if not m.startswith(head)]:
            raise InputError(f"backbone weights {path}: do not fit {backbone} ({len(unexpected)} unexpected keys)")
    parent, _, last = head_name(net).rpartition(".")
    owner = net.get_submodule(parent) if parent else net
    setattr(owner, last, torch.nn.Linear(getattr(owner, last).in_features, n_classes))
    if freeze_backbone:
        freeze_all_but_head(net)
    return net


def head_name(net) -> str:
    """The module name of the network's last linear layer: ``fc`` of a ResNet,
    ``classifier.3`` of a MobileNetV3, ``classifier.1`` of an EfficientNet."""
    import torch

    return [name for name, module in net.named_modules() if isinstance(module, torch.nn.Linear)][-1]


def freeze_all_but_head(net) -> None:
    """Only the classifier after the pooled features trains (a MobileNetV3's two layers)."""
    head = "fc." if hasattr(net, "fc") else "classifier."
    for name, param in net.named_parameters():
        param.requires_grad = name.startswith(head)


def pooled_and_logits(net, x):
    """(features (N, D + M), logits (N, C)) of a normalised (N, 3, H, W) batch: torchvision's
    forward, with the feature maps averaged at two depths (what the reliability checks read).

    Columns [0, D) are the last stage's pooled features (the classifier's input,
    :func:`pooled_width`); columns [D, D + M) average the feature map that enters the last
    downsampling stage (a ResNet's layer3), which still tells textures and plain surfaces
    from a hand's.
    """
    import torch

    if hasattr(net, "fc"):
        stages = [net.layer1, net.layer2, net.layer3, net.layer4]
        x = net.maxpool(net.relu(net.bn1(net.conv1(x))))
    else:  # MobileNetV3 and EfficientNet: features, pool, classifier
        stages = list(net.features)
    middle = x
    for stage in stages:
        out = stage(x)
        if out.shape[-1] < x.shape[-1]:
            middle = x
        x = out
    pooled = torch.flatten(net.avgpool(x), 1)
    logits = net.fc(pooled) if hasattr(net, "fc") else net.classifier(pooled)
    return torch.cat([pooled, middle.mean(dim=(2, 3))], dim=1), logits


def pooled_width(net) -> int:
    """D: how many of :func:`pooled_and_logits`'s feature columns are the last stage's."""
    import torch

    head = net.fc if hasattr(net, "fc") else net.classifier
    return next(m for m in head.modules() if isinstance(m, torch.nn.Linear)).in_features


def torch_before_gl() -> None:
    """Import torch now, in a process that will both render and run the CNN.

    Importing torch's triton dependency after an EGL context has existed in the process
    crashes with a segmentation fault; importing it first is safe. torch imports triton
    lazily (the first optimiser step does), so triton is imported here explicitly.
    """
    import torch  # noqa: F401

    try:
        import triton  # noqa: F401
    except ImportError:  # CPU-only torch wheels may come without triton
        pass
