"""Study archives (arcmax.data.archive): determinism, manifest, verification, unsafe members.

Round trip on the session's archive (tests/configs/small.yaml): verify OK; alter one byte of a
member in a copy, drop a member, add a member: ``arcmax verify`` names each file and exits
non-zero.  Hand-made archives check that unsafe members are rejected without extraction.
"""

from __future__ import annotations

import gzip
import io
import json
import tarfile
from pathlib import Path

import pytest
import yaml

from arcmax.cli import main as cli_main
from arcmax.data.container import archive_bytes, build_archive
from arcmax.data.verify import verify_archive


def _members(data: bytes) -> dict[str, bytes]:
    out = {}
    with tarfile.open(fileobj=io.BytesIO(data), mode="r:gz") as tar:
        for member in tar:
            if member.isfile():
                out[member.name] = tar.extractfile(member).read()
    return out


def _repack(members: dict[str, bytes], path: Path, extra: list[tarfile.TarInfo] = ()) -> Path:
    """A plain (non-deterministic) tar.gz of ``members`` plus raw ``extra`` members."""
    with tarfile.open(path, "w:gz") as tar:
        for name, data in members.items():
            info = tarfile.TarInfo(name)
            info.size = len(data)
            tar.addfile(info, io.BytesIO(data))
        for info in extra:
            tar.addfile(info, io.BytesIO(b"x" * info.size) if info.isfile() else None)
    return path


@pytest.fixture()
def small_archive(small_run: Path) -> Path:
    return small_run / "results" / "small.tar.gz"


def test_session_archive_verifies_and_holds_everything(small_archive: Path) -> None:
    assert verify_archive(small_archive) == []
    assert cli_main(["verify", str(small_archive)]) == 0
    members = _members(small_archive.read_bytes())
    names = set(members)
    for name in (
        "README.md",
        "manifest.json",
        "config.yaml",
        "software.json",
        "source/uv.lock",
        "source/pyproject.toml",
        "source/config/config.yaml",
        "source/src/arcmax/engine.py",
        "maxima.parquet",
        "maxima.csv",
        "fits/fits.parquet",
        "fits/fits.csv",
        "figures/fig9_fits.png",
        "figures/fig9_fits.pdf",
        "sweeps/model=linear/shard-0000.parquet",
        "optima/model=linear/shard-0000.parquet",
    ):
        assert f"small/{name}" in names, name
    manifest = json.loads(members["small/manifest.json"])
    assert set(manifest["files"]) == {n[len("small/") :] for n in names} - {"manifest.json"}
    card = members["small/README.md"].decode()
    for words in (
        "arc_length",
        "| m |",
        "pandas",
        "read_parquet",
        "DuckDB",
        "hive_partitioning",
        "theta_max_deg",
        "--touch",
    ):
        assert words in card
    assert members["small/source/uv.lock"] == (Path(__file__).parents[1] / "uv.lock").read_bytes()
    versions = json.loads(members["small/software.json"])
    assert {"arcmax", "numpy", "snakemake", "python"} <= set(versions)


def test_archive_is_deterministic(small_archive: Path) -> None:
    """Sorted members, fixed times, owners and modes, gzip without time or name."""
    data = small_archive.read_bytes()
    assert data[4:8] == b"\0\0\0\0"  # gzip MTIME
    with tarfile.open(small_archive) as tar:
        infos = tar.getmembers()
    assert [i.name for i in infos] == sorted(i.name for i in infos)
    assert {(i.mtime, i.uid, i.gid, i.uname, i.gname) for i in infos} == {(0, 0, 0, "", "")}
    members = _members(data)
    rebuilt = archive_bytes(
        "small", {k[len("small/") :]: v for k, v in members.items() if k != "small/manifest.json"}
    )
    assert rebuilt == data


def test_one_altered_byte_names_the_file(small_archive: Path, tmp_path: Path) -> None:
    members = _members(small_archive.read_bytes())
    target = "small/sweeps/model=quadratic/shard-0000.parquet"
    data = bytearray(members[target])
    data[len(data) // 2] ^= 0x01
    members[target] = bytes(data)
    copy = _repack(members, tmp_path / "altered.tar.gz")
    problems = verify_archive(copy)
    assert len(problems) == 1 and problems[0].startswith(target) and "altered" in problems[0]
    assert cli_main(["verify", str(copy)]) == 1


@pytest.mark.parametrize("where", [0.05, 0.3, 0.5, 0.7, 0.95])
def test_one_altered_byte_of_the_compressed_file_is_reported(
    small_archive: Path, tmp_path: Path, where: float
) -> None:
    # Wherever the byte lands (tar header, file data, manifest), the damage is reported: a
    # header that no longer parses ends tarfile's listing quietly, so the verifier reads the
    # stream to its end and checks gzip's CRC.
    data = bytearray(small_archive.read_bytes())
    data[int(len(data) * where)] ^= 0xFF
    copy = tmp_path / "damaged.tar.gz"
    copy.write_bytes(bytes(data))
    problems = verify_archive(copy)
    assert problems
    assert any("small/" in p for p in problems), problems  # names the member it broke in


@pytest.mark.parametrize(
    "damage", ["cut 1", "cut 8", "cut 12", "cut 20", "crc", "length", "garbage", "member"]
)
def test_a_damaged_gzip_container_is_reported(
    small_archive: Path, tmp_path: Path, damage: str
) -> None:
    """tarfile stops at the tar's end and reads neither gzip's trailer nor what follows: a
    file cut short by a few bytes, a wrong CRC or length, or data after the end had passed,
    though ``tar -xzf`` refuses the first two kinds."""
    import gzip

    data = bytearray(small_archive.read_bytes())
    if damage.startswith("cut"):
        del data[-int(damage.split()[1]) :]
    elif damage == "crc":
        data[-6] ^= 0x01
    elif damage == "length":
        data[-2] ^= 0x01
    elif damage == "garbage":
        data += b"appended"
    else:
        data += gzip.compress(b"more", mtime=0)
    copy = tmp_path / "damaged.tar.gz"
    copy.write_bytes(bytes(data))
    problems = verify_archive(copy)
    assert problems and any("compressed stream" in p for p in problems), problems
    assert cli_main(["verify", str(copy)]) == 1
    assert verify_archive(small_archive) == []


def test_a_renamed_top_folder_is_reported(small_archive: Path, tmp_path: Path) -> None:
    """Every member moved from small/ to other/ kept every checksum, and restored it would
    have made results/other/ of study 'small'."""
    members = _members(small_archive.read_bytes())
    moved = {"other/" + name.split("/", 1)[1]: data for name, data in members.items()}
    problems = verify_archive(_repack(moved, tmp_path / "renamed.tar.gz"))
    assert len(problems) == 1 and "not the study's name 'small'" in problems[0], problems


def test_missing_and_unexpected_files(small_archive: Path, tmp_path: Path) -> None:
    members = _members(small_archive.read_bytes())
    gone = "small/figures/fig8_theta_max_vs_exponent.pdf"
    del members[gone]
    members["small/notes.txt"] = b"added later\n"
    problems = verify_archive(_repack(members, tmp_path / "changed.tar.gz"))
    assert any(p.startswith(gone) and "missing" in p for p in problems)
    assert any(p.startswith("small/notes.txt") and "unexpected" in p for p in problems)
    assert len(problems) == 2


def test_missing_manifest(tmp_path: Path) -> None:
    path = _repack({"study/a.txt": b"a"}, tmp_path / "nomanifest.tar.gz")
    assert any("manifest.json: missing" in p for p in verify_archive(path))


def _link(name: str, target: str, kind: bytes) -> tarfile.TarInfo:
    info = tarfile.TarInfo(name)
    info.type = kind
    info.linkname = target
    return info


@pytest.mark.parametrize(
    ("member", "reason"),
    [
        (tarfile.TarInfo("/etc/evil"), "absolute path"),
        (tarfile.TarInfo("study/../../evil"), "'..'"),
        (_link("study/link", "/etc/passwd", tarfile.SYMTYPE), "outside"),
        (_link("study/link", "../../x", tarfile.SYMTYPE), "outside"),
        (_link("study/hard", "/etc/passwd", tarfile.LNKTYPE), "outside"),
        (_link("study/inside", "a.txt", tarfile.SYMTYPE), "link"),
    ],
)
def test_unsafe_members_are_rejected_without_extraction(
    member: tarfile.TarInfo, reason: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    good = archive_bytes("study", {"a.txt": b"a"})
    members = _members(good)
    path = _repack(members, tmp_path / "unsafe.tar.gz", extra=[member])
    monkeypatch.chdir(tmp_path)
    problems = verify_archive(path)
    assert any("unsafe member rejected" in p and reason in p for p in problems), problems
    assert not (tmp_path / "evil").exists() and not Path("/etc/evil").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["unsafe.tar.gz"]


def test_build_is_atomic(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A failed archive step leaves no partial .tar.gz under its final name, nor a temp file."""
    final = tmp_path / "study.tar.gz"

    import gzip

    real_write = gzip.GzipFile.write

    def broken(self, data):  # the disk fills after some bytes of the stream are out
        real_write(self, data[:10])
        self.fileobj.flush()
        raise OSError("disk full")

    monkeypatch.setattr(gzip.GzipFile, "write", broken)
    with pytest.raises(OSError, match="disk full"):
        build_archive(final, "study", {"a.txt": b"a"})
    monkeypatch.undo()
    assert list(tmp_path.iterdir()) == []


def test_member_names_must_be_relative() -> None:
    for bad in ("/abs", "../up", "a/../../b"):
        with pytest.raises(ValueError, match="relative"):
            archive_bytes("s", {bad: b""})


def test_gzip_header_has_no_name(tmp_path: Path) -> None:
    data = build_archive(tmp_path / "s.tar.gz", "s", {"a": b"1"}).read_bytes()
    assert data[3] & 0x08 == 0  # FNAME flag unset
    assert gzip.decompress(data)  # a valid gzip stream


# --- verify hardening: bad manifest entries, bounded memory, duplicates --------------------


def _manifest_archive(path: Path, manifest: bytes, files: dict[str, bytes] | None = None) -> Path:
    members = {f"study/{n}": d for n, d in (files or {"a.txt": b"a"}).items()}
    members["study/manifest.json"] = manifest
    return _repack(members, path)


@pytest.mark.parametrize(
    ("files", "entry"),
    [
        ({"a.txt": "0" * 64}, "'a.txt'"),  # a string, not an object
        ({"a.txt": ["sha", 1]}, "'a.txt'"),
        ({"a.txt": {"sha256": "0" * 64}}, "'a.txt'"),  # no size
        ({"a.txt": {"sha256": "0" * 64, "size": True}}, "'a.txt'"),
        ({"a.txt": {"sha256": "0" * 64, "size": -1}}, "'a.txt'"),
        ({"a.txt": {"sha256": 12, "size": 1}}, "'a.txt'"),
        ({"a.txt": {"sha256": "xyz", "size": 1}}, "'a.txt'"),
    ],
)
def test_bad_manifest_entries_are_reported_not_raised(
    files: dict, entry: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    manifest = json.dumps(
        {"format": "arcmax-archive-manifest/1", "algorithm": "sha256", "files": files}
    ).encode()
    path = _manifest_archive(tmp_path / "bad.tar.gz", manifest)
    problems = verify_archive(path)
    assert any("unreadable manifest entry" in p and entry in p for p in problems), problems
    assert cli_main(["verify", str(path)]) == 1
    captured = capsys.readouterr()
    assert "Traceback" not in captured.out + captured.err


@pytest.mark.parametrize(
    "manifest",
    [
        b"{not json",
        b'{"files": ["a.txt"]}',
        b'["files"]',
        b'{"nofiles": 1}',
        b"\xff\xfe",
        # Fields taken on trust before: a digest it does not use, a format it does not read,
        # a key twice (json.loads keeps the last).
        b'{"format": "arcmax-archive-manifest/1", "algorithm": "md5", "files": {}}',
        b'{"format": "other/1", "algorithm": "sha256", "files": {}}',
        b'{"format": "arcmax-archive-manifest/1", "algorithm": "sha256", "files": {}, '
        b'"files": {}}',
    ],
)
def test_unreadable_manifests_are_reported(manifest: bytes, tmp_path: Path) -> None:
    problems = verify_archive(_manifest_archive(tmp_path / "bad.tar.gz", manifest))
    assert any("unreadable manifest" in p for p in problems), problems


def test_verify_memory_is_bounded_by_the_metadata_cap(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A small archive holding a huge manifest of spaces: not read whole into memory."""
    import tracemalloc

    import arcmax.data.verify as archive

    assert archive.MAX_METADATA_BYTES <= 64 << 20
    monkeypatch.setattr(archive, "MAX_METADATA_BYTES", 1 << 20)
    huge = 48 << 20
    path = tmp_path / "spaces.tar.gz"
    with tarfile.open(path, "w:gz", compresslevel=1) as tar:
        for name in ("study/manifest.json", "study/ro-crate-metadata.json"):
            info = tarfile.TarInfo(name)
            info.size = huge
            tar.addfile(info, io.BytesIO(b" " * huge))
    assert path.stat().st_size < huge // 100  # small on disk
    tracemalloc.start()
    try:
        problems = verify_archive(path)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert any("manifest.json: larger than 1048576 bytes, not read" in p for p in problems)
    # About 12 MB whatever the member's size (chunks of 1 MiB, buffers of tarfile and gzip):
    # far from the 96 MiB of the two members.
    assert peak < 16 << 20, peak


def test_duplicate_members_are_rejected(small_archive: Path, tmp_path: Path) -> None:
    """A tampered copy followed by the genuine one: tar would extract the genuine last copy,
    tools that read the first would see the tampered one; verify rejects the archive."""
    members = _members(small_archive.read_bytes())
    target = "small/maxima.csv"
    tampered = members[target].replace(b"1", b"2", 1)
    path = tmp_path / "dup.tar.gz"
    with tarfile.open(path, "w:gz") as tar:
        for name, data in [(target, tampered), *members.items()]:
            info = tarfile.TarInfo(name)
            info.size = len(data)
            tar.addfile(info, io.BytesIO(data))
    problems = verify_archive(path)
    assert problems == [
        f"{target}: appears 2 times in the archive; duplicate members are rejected"
    ]
    assert cli_main(["verify", str(path)]) == 1


def test_the_source_holds_the_grid_sheet_of_a_study_inside_the_project(tmp_path: Path) -> None:
    """A study from a sheet reruns from the archive's source/ only if the sheet is there, at
    the path its config gives; a sheet outside the project cannot be put there."""
    from arcmax.data.archive import source_files

    (tmp_path / "Snakefile").write_text("")
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text("study: x\n")
    sheet = tmp_path / "sheets" / "grid.tsv"
    sheet.parent.mkdir()
    sheet.write_text("model\tn\tv0\tp\n")
    plain = source_files(tmp_path)
    assert plain == [tmp_path / "Snakefile", tmp_path / "config" / "config.yaml"]
    assert source_files(tmp_path, "sheets/grid.tsv") == [*plain, tmp_path / "sheets/grid.tsv"]
    assert source_files(tmp_path, sheet) == [*plain, sheet]  # absolute, inside
    assert source_files(tmp_path, "config/config.yaml") == plain  # already there
    outside = tmp_path.parent / "elsewhere.tsv"
    outside.write_text("model\tn\tv0\tp\n")
    assert source_files(tmp_path, outside) == plain
    assert source_files(tmp_path, "sheets/missing.tsv") == plain


def test_a_linked_source_file_is_archived_under_its_own_name(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """build_study_archive had followed links: a config/ file linked to one outside the
    project crashed the build, and one linked inside was stored under its target's name."""
    from arcmax.data import archive
    from arcmax.data.archive import build_study_archive, source_files

    # The source's paths only: a study without results (its data checks are tested above).
    monkeypatch.setattr(archive, "_check_consistent", lambda config, members: None)

    project, elsewhere = tmp_path / "project", tmp_path / "elsewhere"
    (project / "config").mkdir(parents=True)
    elsewhere.mkdir()
    (project / "Snakefile").write_text("# the workflow\n")
    for name in archive.REQUIRED_SOURCES[1:]:  # the rest of a complete source, as stubs
        (project / name).parent.mkdir(parents=True, exist_ok=True)
        (project / name).write_text(f"# {name}\n")
    (elsewhere / "sheet.tsv").write_text("model\tn\tv0\tp\n")
    (project / "config" / "sheet.tsv").symlink_to(elsewhere / "sheet.tsv")
    (project / "local.tsv").write_text("local\n")
    (project / "config" / "local.tsv").symlink_to(project / "local.tsv")
    from arcmax.study import load_study, resolved_config

    repo = Path(__file__).parents[1]
    config = yaml.safe_load((repo / "config" / "config.yaml").read_text())
    schemas = repo / "workflow" / "schemas"
    config = resolved_config(
        load_study(config, schemas / "config.schema.yaml", schemas / "grid_sheet.schema.yaml")
    )
    study = project / "results" / "paper"
    study.mkdir(parents=True)
    sources = source_files(project)
    assert project / "config" / "sheet.tsv" in sources
    out = build_study_archive(
        tmp_path / "paper.tar.gz",
        root=study,
        files=[],
        config=config,
        sources=[str(path) for path in sources],
        source_root=project,
    )
    members = _members(out.read_bytes())
    assert members["paper/source/config/sheet.tsv"] == b"model\tn\tv0\tp\n"
    assert members["paper/source/config/local.tsv"] == b"local\n"
    assert "paper/source/local.tsv" not in members
