"""``lfo train`` and ``lfo recognize``: the grasp-type CNN p(g|i) and its fusion with affordance."""

from __future__ import annotations

import os
import sys

from lfo.cli.output import emit_json, table
from lfo.cli.values import add_hand_box, integer, positive, seed


def register(commands) -> None:
    from lfo.recognition.network import BACKBONES

    p = commands.add_parser("train", help="train the grasp-type CNN on a labelled image set")
    p.add_argument(
        "dataset", nargs="+",
        help="manifest.csv (lfo synth) or a folder in the sample code's layout; several are trained on together",
    )
    p.add_argument("-o", "--output", required=True, help="checkpoint file to write")
    p.add_argument("--backbone", choices=BACKBONES, default="resnet18", help="torchvision network (default resnet18)")
    p.add_argument("--size", type=integer(32, 512), default=128, help="input size in pixels (default 128)")
    p.add_argument("--epochs", type=integer(1), default=30, help="at most this many epochs (default 30)")
    p.add_argument(
        "--patience", type=integer(1), default=3, help="stop after this many epochs without a better valid accuracy"
    )
    p.add_argument("--batch", type=integer(1), default=32, help="images per batch (default 32)")
    p.add_argument("--lr", type=positive, default=1e-3, help="Adam learning rate (default 0.001)")
    p.add_argument("--seed", type=seed, default=0)
    p.add_argument("--threads", type=integer(1), default=os.cpu_count(), help="torch CPU threads")
    p.add_argument("--weights", metavar="FILE", help="local backbone weights to start from (e.g. ImageNet)")
    p.add_argument(
        "--init",
        metavar="CKPT",
        help="fine-tune this checkpoint on the dataset (e.g. your own labelled photos): its backbone, classes, "
        "input size and prior are kept (--backbone and --size are then ignored); calibrate the result again",
    )
    p.add_argument("--freeze-backbone", action="store_true", help="train only the head (the sample code's way)")
    p.add_argument("--no-flip", action="store_true", help="no random horizontal reflection")
    p.add_argument(
        "--augment",
        choices=("paper", "strong", "randconv"),
        default="paper",
        help="paper: reflection, translation, HSV shifts; strong: also crops, TrivialAugment, JPEG, grayscale, "
        "blur and noise (for photos unlike the renders); randconv: also random convolutions that restyle half "
        "the images (textures and colours change, shapes stay)",
    )
    p.add_argument("--per-type", type=integer(1), help="use at most N training images per grasp type")
    p.add_argument("--half", action="store_true", help="store the weights in float16 (half the file size)")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(run=run_train)

    p = commands.add_parser(
        "calibrate",
        help="say how sure a model is: temperature and out-of-distribution threshold, stored in the checkpoint",
        description="Fit the temperature of p(g|i) and the out-of-distribution score's threshold on "
        "held-out renders, the feature statistics and the left/right head on the training looks, with "
        "--no-hand the no-hand head, and write them into the checkpoint.",
    )
    p.add_argument("model", help="checkpoint to calibrate")
    p.add_argument(
        "--fit", required=True, nargs="+", metavar="DATASET", help="the training looks (the train split of each is used)"
    )
    p.add_argument(
        "--heldout", required=True, nargs="+", metavar="DATASET", help="renders never trained on (e.g. lfo synth --set ycb-mimic)"
    )
    p.add_argument(
        "--no-hand", nargs="+", default=(), metavar="DATASET", help="renders with no hand (lfo synth --set no-hand, no-hand-empty)"
    )
    p.add_argument("-o", "--output", help="checkpoint to write (default: the model, replaced)")
    p.add_argument("--threads", type=integer(1), default=os.cpu_count(), help="torch CPU threads")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(run=run_calibrate)

    p = commands.add_parser(
        "onnx",
        help="export a checkpoint to ONNX, which recognize and teach run with onnxruntime (no torch)",
        description="Write the model as ONNX (uint8 RGB images in; pooled features and logits out) with the "
        "checkpoint's classes, prior and calibration in its metadata. The outputs equal torch's to 1e-5.",
    )
    p.add_argument("model", help="checkpoint (.pt) to export")
    p.add_argument("-o", "--output", help="ONNX file to write (default: the checkpoint's name with .onnx)")
    p.set_defaults(run=run_onnx)

    p = commands.add_parser(
        "evaluate",
        help="measure the recognizer on labelled photos: accuracy, balanced accuracy, top-3, confusion, calibration",
    )
    p.add_argument(
        "dataset",
        help="a CSV (image or path, grasp or grasp_type, object, optional hand_box 'x0 y0 x1 y1') "
        "or a folder in the sample code's layout",
    )
    p.add_argument("--model", metavar="CKPT", help="checkpoint (default: the shipped model)")
    p.add_argument("--db", metavar="FILE", help="affordance database")
    p.add_argument("--out", required=True, metavar="DIR", help="folder for metrics.json, summary.md and the plots")
    p.add_argument("--json", action="store_true", help="print metrics.json")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(run=run_evaluate)

    p = commands.add_parser(
        "recognize", help="grasp type of an image (or a folder), fused with the object's affordance"
    )
    p.add_argument("--image", required=True, help="image file, or a folder of images for batch inference")
    add_hand_box(p)
    group = p.add_mutually_exclusive_group()
    group.add_argument("--object", metavar="NAME", help="object name")
    group.add_argument("--instruction", metavar="TEXT", help="verbal instruction; the object is parsed from it")
    p.add_argument("--model", metavar="CKPT", help="checkpoint (default: the shipped model)")
    p.add_argument("--kind", choices=("varied", "uniform"), default="varied")
    p.add_argument("--db", metavar="FILE", help="affordance database")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=run_recognize)


def run_train(args) -> int:
    from lfo.recognition.train import TrainConfig, train_on_dataset
    from lfo_base.atomic import check_writable
    from lfo_base.errors import NotFoundError

    if args.weights and not os.path.isfile(args.weights):
        raise NotFoundError(f"--weights {args.weights}: file does not exist")
    if args.init and not os.path.isfile(args.init):
        raise NotFoundError(f"--init {args.init}: file does not exist")
    check_writable(args.output)  # before minutes of training, not after
    config = TrainConfig(
        backbone=args.backbone,
        input_size=args.size,
        epochs=args.epochs,
        patience=args.patience,
        batch_size=args.batch,
        lr=args.lr,
        seed=args.seed,
        threads=args.threads,
        freeze_backbone=args.freeze_backbone,
        weights=args.weights,
        init=args.init,
        flip=not args.no_flip,
        augment=args.augment,
    )
    recognizer, skipped = train_on_dataset(args.dataset, config, per_type=args.per_type, progress=not args.quiet)
    from lfo.recognition.distributed import current_world

    if not current_world().main:  # under torchrun, process 0 reports and writes
        return 0
    for path, why in skipped[:20]:
        print(f"lfo: skipped {path}: {why}", file=sys.stderr)
    classes = recognizer.classes
    path = recognizer.save(args.output, half=args.half)
    m = recognizer.metrics
    print(
        f"wrote {path}: {recognizer.backbone} {recognizer.input_size}px, {len(classes)} classes, {m['n_train']} train / "
        f"{m['n_valid']} valid images, best valid accuracy {m['valid_accuracy']:.3f} at epoch {m['best_epoch']} "
        f"of {m['epochs_run']}, {m['train_seconds']:.0f} s"
    )
    return 0


def run_evaluate(args) -> int:
    from lfo.affordance import resolve_db
    from lfo.recognition.evaluate import METHODS, evaluate, write_report
    from lfo.recognition.recognizer import Recognizer
    from lfo_base.errors import InputError

    if os.path.exists(args.out) and not os.path.isdir(args.out):
        raise InputError(f"--out {args.out}: exists and is not a folder")
    db = resolve_db(args.db)
    recognizer = Recognizer.load(args.model)
    result = evaluate(recognizer, args.dataset, db, progress=not args.quiet)
    write_report(result, args.out)
    metrics = result.metrics()
    for image, why in result.skipped[:10]:
        print(f"lfo: skipped {image}: {why}", file=sys.stderr)
    if args.json:
        emit_json(metrics)
    else:
        rows = [(m, metrics[m]["accuracy"], metrics[m]["balanced_accuracy"], metrics[m]["top3"], metrics[m]["ece"]) for m in METHODS]
        print(table(rows, ("method", "accuracy", "balanced", "top-3", "ECE")))
        print(
            f"{args.dataset}: {metrics['images']} images, {len(result.skipped)} skipped, "
            f"{metrics['flagged_unreliable']:.1%} flagged unreliable; report in {args.out}"
        )
    return 0 if metrics["images"] else 2


def _evidence_word(evidence: dict | None) -> str:
    if evidence is None:
        return "not checked"
    return "reliable" if evidence["reliable"] else "UNRELIABLE"


def run_calibrate(args) -> int:
    import dataclasses

    import torch

    from grasp_map.taxonomy import default_taxonomy
    from lfo.recognition.recognizer import Recognizer
    from lfo.recognition.reliability import calibrate
    from lfo_base.atomic import check_writable

    output = args.output or args.model
    check_writable(output)
    torch.set_num_threads(args.threads)
    recognizer = Recognizer.load(args.model, runtime="torch")
    calibration = calibrate(recognizer, args.fit, args.heldout, default_taxonomy(), args.no_hand, progress=not args.quiet)
    half = all(v.dtype == torch.float16 for v in _stored_weights(args.model))
    dataclasses.replace(recognizer, calibration=calibration).save(output, half=half)
    i = calibration.info
    print(
        f"wrote {output}: temperature {calibration.temperature:.3f} (held-out ECE {i['heldout_ece_before']:.3f} -> "
        f"{i['heldout_ece_after']:.3f}), out-of-distribution threshold {calibration.threshold:.3f} "
        f"({i['heldout_flagged']:.1%} of the {i['n_heldout']} held-out images above it)"
    )
    if calibration.presence is not None:
        h = calibration.presence.info
        print(
            f"  no-hand head: {h['fit_no_hands_flagged']:.1%} of the no-hand renders and "
            f"{h['heldout_hands_flagged']:.1%} of the held-out images of hands above p {h['no_hand']}"
        )
    return 0


def run_onnx(args) -> int:
    from pathlib import Path

    from lfo.recognition.portable import export_onnx
    from lfo.recognition.recognizer import Recognizer
    from lfo_base.atomic import check_writable

    output = args.output or str(Path(args.model).with_suffix(".onnx"))
    if os.path.abspath(output) == os.path.abspath(args.model):
        from lfo_base.errors import InputError

        raise InputError(f"-o {output}: would replace the checkpoint it is exported from")
    check_writable(output)
    recognizer = Recognizer.load(args.model, runtime="torch")
    export_onnx(recognizer, output, checkpoint=Path(args.model).read_bytes())
    size = os.path.getsize(output) / 2**20
    print(f"wrote {output}: {recognizer.backbone} {recognizer.input_size}px, {len(recognizer.classes)} classes, {size:.1f} MiB")
    return 0


def _stored_weights(path):
    import torch

    return [v for v in torch.load(path, map_location="cpu", weights_only=True)["state_dict"].values() if v.is_floating_point()]


def run_recognize(args) -> int:
    from pathlib import Path

    from lfo.affordance import resolve_db
    from lfo.datasets import parse_hand_box
    from lfo.recognition.recognize import fuse_image
    from lfo.recognition.recognizer import Recognizer
    from lfo_base.errors import InputError

    box = None if args.hand_box is None else parse_hand_box(args.hand_box)  # before the model loads
    if not Path(args.image).is_dir():
        from lfo.recognition.images import check_image

        check_image(args.image)
    db = resolve_db(args.db)
    recognizer = Recognizer.load(args.model)
    object_name = args.object
    if args.instruction is not None:
        from lfo.parsing import parse_instruction

        object_name = parse_instruction(args.instruction, db).object
    target = Path(args.image)
    if target.is_dir():
        if args.hand_box is not None:
            raise InputError("--hand-box is for one image; give a folder's boxes in a CSV to lfo evaluate")
        return _recognize_folder(recognizer, target, db, object_name, args)
    from lfo.recognition.images import load_image

    image = load_image(target, recognizer.input_size, box)
    result = fuse_image(recognizer, image, db, object_name, args.kind, str(target))
    if args.json:
        emit_json(result.to_dict())
        return 0
    m = result.match
    print(f"image {target} (model {recognizer.source})")
    print(
        f"object {object_name!r} -> "
        + (f"{m.key} ({m.method}, score {m.score:.2f})" if m is not None and m.found else "no affordance: CNN only")
    )
    tax = db.taxonomy
    rows = [
        (
            ("> " if g == result.grasp_type else "  ") + g,
            result.p_image[g],
            (result.affordance or {}).get(g, 0.0) if result.affordance is not None else "-",
            result.posterior[g],
        )
        for g in tax.ids
    ]
    print(table(rows, ("grasp type", "p(g|i)", f"p(g|o) {args.kind}", "p(g|i,o)")))
    e = result.evidence
    if e is not None:
        from lfo.recognition.recognizer import ImageCheck

        why = ImageCheck(e["score"], e["threshold"], e.get("p_no_hand")).why_unreliable()
        no_hand = f", p(no hand) {e['p_no_hand']:.2f}" if "p_no_hand" in e else ""
        verdict = f"UNRELIABLE: {why}" if why else "reliable"
        print(f"image evidence: out-of-distribution score {e['score']:.2f} (threshold {e['threshold']:.2f}){no_hand}: {verdict}")
    print(
        f"answer: {result.grasp_type} ({result.method})"
        + (f"  [flags: {', '.join(result.flags)}]" if result.flags else "")
    )
    return 0


def _recognize_folder(recognizer, folder, db, object_name, args) -> int:
    import numpy as np
    from tqdm import tqdm

    from lfo.datasets import IMAGE_SUFFIXES
    from lfo.recognition.images import load_image
    from lfo.recognition.recognize import fuse_images
    from lfo_base.errors import InputError, LfoError

    files = sorted(p for p in folder.rglob("*") if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES)
    if not files:
        raise InputError(f"{folder}: no JPEG or PNG images")
    results, skipped = [], []
    for start in tqdm(range(0, len(files), 32), desc="recognize", unit="batch", disable=args.json, dynamic_ncols=True):
        batch, names = [], []
        for path in files[start : start + 32]:
            try:
                batch.append(load_image(path, recognizer.input_size))
                names.append(path)
            except LfoError as err:
                skipped.append({"image": str(path), "error": str(err)})
        if batch:
            results += fuse_images(recognizer, np.stack(batch), db, object_name, args.kind, names)
    code = 2 if not results else 0  # every image unreadable: the run failed
    if args.json:
        emit_json({"results": [r.to_dict() for r in results], "skipped": skipped})
        return code
    if results:
        print(
            table(
                (
                    (r.image, r.grasp_type, max(r.posterior.values()), r.method, _evidence_word(r.evidence))
                    for r in results
                ),
                ("image", "grasp type", "p(g|i,o)", "method", "image evidence"),
            )
        )
    for s in skipped:
        print(f"lfo: skipped {s['image']}: {s['error']}", file=sys.stderr)
    last = f"{folder}: {len(files)} images: {len(results)} recognised, {len(skipped)} skipped (unreadable)"
    print(last + ("; every image failed" if not results else ""))
    return code
