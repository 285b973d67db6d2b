"""The trainer's own reading of results.csv, against the polars reading it replaces."""

import pytest

pytest.importorskip("ultralytics")

from tomato_edge_tools._ultralytics_trainer import read_results  # noqa: E402

pytestmark = pytest.mark.train

# As ultralytics 8.4 writes it: the header once, then one row of %.6g numbers per epoch.
RESULTS = (
    "epoch,time,train/box_loss,metrics/mAP50(B),lr/pg0\n"
    "1,1839.88,2.01987,0.7047,0.0003\n"
    "2,3979.95,1.88505,0.70895,1\n"
)


def test_reads_the_file_as_polars_did(tmp_path):
    pl = pytest.importorskip("polars")
    path = tmp_path / "results.csv"
    path.write_text(RESULTS)
    ours = read_results(path)
    assert ours == pl.read_csv(path.read_bytes(), infer_schema_length=None).to_dict(as_series=False)
    assert ours["epoch"] == [1, 2] and all(type(v) is int for v in ours["epoch"])
    assert ours["lr/pg0"] == [0.0003, 1.0] and all(type(v) is float for v in ours["lr/pg0"])


def test_a_file_with_no_epochs_yet_has_its_columns_and_no_values(tmp_path):
    path = tmp_path / "results.csv"
    path.write_text(RESULTS.splitlines()[0] + "\n")
    names = RESULTS.splitlines()[0].split(",")
    assert read_results(path) == {name: [] for name in names}


@pytest.mark.parametrize("text", [None, "epoch,time\n1\n", "epoch,time\n1,fast\n", b"\xff\xfe\x00"])
def test_a_missing_short_or_garbled_file_reads_as_nothing(tmp_path, text):
    path = tmp_path / "results.csv"
    if isinstance(text, bytes):
        path.write_bytes(text)
    elif text is not None:
        path.write_text(text)
    assert read_results(path) == {}
