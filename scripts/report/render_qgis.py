"""Opens a product folder's tideplan.qgs in QGIS headless (Debian's python3-qgis, no display)
as an analyst would, checks what they would see, and renders two maps into figures/ that the
report embeds: qgis_time_to_target.png (time to target with the paths, isochrones and target)
and qgis_rendezvous.png (the rendezvous bands and lines, the plans' paths) when there are
rendezvous plans, qgis_mission.png (total mission time, legs, sites and stops) with a mission,
qgis_energy.png (the least energy to the target with the paths) with energy plans,
qgis_depth.png (the time choosing the travel depth saves, with the paths) with travel depths.

Checks, each a line on stderr and exit status 1 when it fails: every layer valid and in the
project's CRS, the styles of the project and of the GeoPackage's layer_styles applied, the
temporal controller's range equal to the trajectories' time span, times read as UTC whatever
TZ says, and the synthetic-forecast note wherever the products come from a synthetic forecast.

Usage: render_qgis.py WORK_DIR [--expect-crs EPSG:32629]. Needs QT_QPA_PLATFORM=offscreen
without a display (set here when unset)."""
import datetime
import os
import sqlite3
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from osgeo import gdal  # noqa: E402
from qgis.core import (QgsApplication, QgsMapRendererSequentialJob, QgsMapSettings, QgsProject,  # noqa: E402
                       QgsRasterLayer, QgsVectorLayer)
from qgis.PyQt.QtCore import QSize, Qt  # noqa: E402
from qgis.PyQt.QtGui import QColor, QFont, QPainter  # noqa: E402

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, file=sys.stderr)
    if not ok:
        failures.append(what)


def utc(text):
    return datetime.datetime.fromisoformat(text.replace("Z", "+00:00"))


def qgis_utc(value):
    """A QDateTime as an aware UTC datetime, whatever its time spec."""
    return datetime.datetime.fromtimestamp(value.toMSecsSinceEpoch() / 1000.0, datetime.timezone.utc)


def layers_by_source(project):
    out = {}
    for layer in project.mapLayers().values():
        src = layer.source()
        key = src.split("layername=")[1].split("|")[0] if "layername=" in src else os.path.basename(src)
        out.setdefault(key, layer)
    return out


def features(gpkg, layer):
    """Features of a GeoPackage layer; 0 when it has no such layer."""
    db = sqlite3.connect(gpkg)
    try:
        if not db.execute("SELECT 1 FROM gpkg_contents WHERE table_name = ?", (layer,)).fetchone():
            return 0
        return db.execute('SELECT count(*) FROM "%s"' % layer).fetchone()[0]
    finally:
        db.close()


def check_project(work, project, expect_crs):
    layers = project.mapLayers().values()
    check(len(layers) > 0, "the project has layers")
    for layer in layers:
        check(layer.isValid(), "layer valid: %s" % layer.name())
        check(layer.crs().authid() == expect_crs, "layer %s in %s (is %s)" % (layer.name(), expect_crs, layer.crs().authid()))
    check(project.crs().authid() == expect_crs, "project CRS %s (is %s)" % (expect_crs, project.crs().authid()))
    by = layers_by_source(project)
    gpkg = os.path.join(work, "tideplan.gpkg")
    expected = {"trajectories": "categorizedSymbol", "departure_points": "categorizedSymbol",
                "isochrones": "singleSymbol"}
    # Layers a scenario has only with rendezvous plans or a mission.
    if features(gpkg, "rendezvous_bands"):
        expected["rendezvous_bands"] = "categorizedSymbol"
    if features(gpkg, "mission_stops"):
        expected.update({"mission_stops": "categorizedSymbol", "mission_sites": "singleSymbol"})
        check("mission_time.tif" in by and by["mission_time.tif"].renderer().type() == "singlebandpseudocolor",
              "mission_time.tif styled as pseudocolour")
    for name, renderer in expected.items():
        layer = by.get(name)
        check(layer is not None and layer.renderer().type() == renderer,
              "project style of %s: %s renderer" % (name, renderer))
    check("isochrones" in by and by["isochrones"].labelsEnabled(), "isochrones labelled in the project")
    check("time_to_target.tif" in by and by["time_to_target.tif"].renderer().type() == "singlebandpseudocolor",
          "time_to_target.tif styled as pseudocolour")
    # Legends in the product's units: durations in min/h, times as UTC clock times.
    for name, units in [("time_to_target.tif", (" min", " h")), ("deploy_time.tif", (" UTC",)),
                        ("arrival_time.tif", (" UTC",)), ("velocity_gain.tif", (" %",))]:
        if name in by:
            labels = [label for label, _ in by[name].renderer().legendSymbologyItems()]
            check(bool(labels) and all(any(u in label for u in units) for label in labels),
                  "legend of %s in its units (%s)" % (name, "; ".join(labels[:3])))

    # The same styles when the GeoPackage is opened alone (its layer_styles table).
    for name, renderer in expected.items():
        alone = QgsVectorLayer("%s|layername=%s" % (gpkg, name), name, "ogr")
        check(alone.isValid() and alone.renderer().type() == renderer,
              "GeoPackage default style of %s: %s renderer (is %s)" % (
                  name, renderer, alone.renderer().type() if alone.isValid() else "invalid"))
    alone = QgsVectorLayer("%s|layername=isochrones" % gpkg, "isochrones", "ogr")
    check(alone.labelsEnabled(), "GeoPackage style labels the isochrones")

    # Times: the stored ISO texts are the truth; QGIS must read the same instants as UTC.
    db = sqlite3.connect(gpkg)
    times = [utc(r[0]) for r in db.execute("SELECT time_iso FROM trajectory_points")]
    rng = project.timeSettings().temporalRange()
    check(bool(times), "trajectory points present")
    if times:
        begin, end = qgis_utc(rng.begin()), qgis_utc(rng.end())
        check(abs((begin - min(times)).total_seconds()) < 1 and abs((end - max(times)).total_seconds()) < 1,
              "temporal controller range %s..%s equals the trajectory span %s..%s" % (begin, end, min(times), max(times)))
    points = by.get("trajectory_points")
    check(points is not None and points.temporalProperties().isActive(), "trajectory points are temporal")
    for name, field, iso_field in [("trajectory_points", "time_utc", "time_iso"), ("departure_points", "time_utc", "time_iso")]:
        layer = by.get(name)
        if layer is None:
            continue
        shown_right = 0
        n = 0
        for f in layer.getFeatures():
            want = utc(f[iso_field])
            got = f[field]
            n += 1
            # time_iso is rounded to the second; what QGIS shows in UTC must be that time.
            shown_right += got.timeSpec() == Qt.UTC and abs((qgis_utc(got) - want).total_seconds()) <= 0.5
        check(n > 0 and shown_right == n, "%s.%s read as UTC with TZ=%s (%d of %d)" % (
            name, field, os.environ.get("TZ", ""), shown_right, n))
    if "departure_points" in by:
        f = next(by["departure_points"].getFeatures())
        shown = f["time_utc"].toString("HH:mm") + " UTC"
        want = utc(f["time_iso"]).strftime("%H:%M") + " UTC"
        check(shown == want, "departure %s shows as %s (%s)" % (f["time_iso"], shown, want))

    # Synthetic: the project, every raster and the GeoPackage say so, or none does.
    meta = [gdal.Open(os.path.join(work, n)).GetMetadataItem("SYNTHETIC_FORECAST")
            for n in sorted(os.listdir(work)) if n.endswith(".tif")]
    meta.append(gdal.OpenEx(gpkg).GetMetadataItem("SYNTHETIC_FORECAST"))
    check(all(m in ("YES", "NO") for m in meta), "SYNTHETIC_FORECAST in every raster and the GeoPackage")
    if "YES" in meta:
        check(all(m == "YES" for m in meta), "every product made from the synthetic forecast says so")
        check("SYNTHETIC" in project.title() and "SYNTHETIC" in project.metadata().abstract(),
              "the project's title and note say the forecast is synthetic")
    return by


def render(project, by, names, path, title):
    """`names` top to bottom. The land layer (obstacles at the window start, low water) goes under
    the maps, as in tideplan.qgs: on top it hid the drying flats' cells at departures when they are
    flooded, the depth plan's best cell among them."""
    layers = [by[n] for n in names if n in by]
    settings = QgsMapSettings()
    settings.setDestinationCrs(project.crs())
    settings.setLayers(layers)
    extent = by["time_to_target.tif"].extent() if "time_to_target.tif" in by else layers[0].extent()
    settings.setExtent(extent)
    settings.setOutputSize(QSize(1400, int(1400 * extent.height() / max(extent.width(), 1))))
    settings.setBackgroundColor(QColor(255, 255, 255))
    settings.setOutputDpi(110)
    job = QgsMapRendererSequentialJob(settings)
    job.start()
    job.waitForFinished()
    image = job.renderedImage()
    painter = QPainter(image)
    painter.setFont(QFont("Sans", 14))
    painter.setPen(QColor(0, 0, 0))
    painter.fillRect(0, 0, image.width(), 34, QColor(255, 255, 255, 200))
    painter.drawText(10, 24, title)
    painter.end()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp.png"
    check(image.save(tmp), "rendered %s" % path)
    os.replace(tmp, path)


def main():
    work = sys.argv[1]
    expect_crs = sys.argv[sys.argv.index("--expect-crs") + 1] if "--expect-crs" in sys.argv else None
    app = QgsApplication([], False)
    app.initQgis()
    project = QgsProject.instance()
    check(project.read(os.path.join(work, "tideplan.qgs")), "QGIS reads tideplan.qgs")
    expect_crs = expect_crs or project.crs().authid()
    by = check_project(work, project, expect_crs)
    synthetic = " (SYNTHETIC forecast)" if "SYNTHETIC" in project.title() else ""
    render(project, by, ["departure_points", "target", "trajectories", "isochrones", "time_to_target.tif", "land"],
           os.path.join(work, "figures", "qgis_time_to_target.png"),
           "QGIS: time to target V(t*, x), optimal paths, isochrones, target" + synthetic)
    gpkg = os.path.join(work, "tideplan.gpkg")
    if features(gpkg, "rendezvous_bands") or features(gpkg, "rendezvous_level_sets"):
        render(project, by, ["departure_points", "target", "trajectories", "rendezvous_level_sets", "rendezvous_bands",
                             "land"],
               os.path.join(work, "figures", "qgis_rendezvous.png"),
               "QGIS: rendezvous bands and same-time lines, the plans' paths" + synthetic)
    if features(gpkg, "mission_stops"):
        render(project, by, ["mission_stops", "mission_sites", "target", "trajectories", "mission_time.tif", "land"],
               os.path.join(work, "figures", "qgis_mission.png"),
               "QGIS: total mission time, the mission's legs, sites and stops" + synthetic)
    if "energy_to_target.tif" in by:
        check(by["energy_to_target.tif"].renderer().type() == "singlebandpseudocolor",
              "energy_to_target.tif styled as pseudocolour")
        render(project, by, ["target", "trajectories", "energy_to_target.tif", "land"],
               os.path.join(work, "figures", "qgis_energy.png"),
               "QGIS: least energy to the target E(t*_E, x), the plans' paths" + synthetic)
    if "depth_saving.tif" in by:
        check(by["depth_saving.tif"].renderer().type() == "singlebandpseudocolor", "depth_saving.tif styled as pseudocolour")
        render(project, by, ["target", "trajectories", "depth_saving.tif", "land"],
               os.path.join(work, "figures", "qgis_depth.png"),
               "QGIS: time saved choosing the travel depth, the depth plans' paths" + synthetic)
    app.exitQgis()
    print("%d checks failed" % len(failures) if failures else "all checks passed", file=sys.stderr)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
