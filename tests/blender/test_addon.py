"""The add-on inside headless Blender: importers, Simplify, errors, cancel, settings."""

import re

import numpy as np
import pytest

from inputs import grid, write_las, write_ply_mesh, write_ply_points

GEO = (650000.0, 6860000.0, 100.0)  # a georeferenced offset: single precision alone would lose decimetres


def test_import_ply_at_national_grid_coordinates(blender, tmp_path):
    """Imports recentre large coordinates around one offset per scene, kept as a custom property;
    the export adds it back. Points get their class colours."""
    vertices, faces, points, labels, instances = grid(offset=GEO)
    write_ply_points(tmp_path / "cloud.ply", points, labels, instances)
    write_ply_mesh(tmp_path / "ground.ply", vertices, faces)
    blender.script(f"""
        import numpy as np
        from bpy_scene import attribute, true_world, world
        from inputs import grid
        vertices, faces, points, labels, instances = grid(offset={GEO})
        bpy.ops.semcollapse.import_points(filepath={str(tmp_path / "cloud.ply")!r})
        obj = bpy.context.active_object
        assert obj.name == "cloud" and obj.type == 'MESH'
        assert len(obj.data.vertices) == len(points) and not obj.data.edges and not obj.data.polygons
        for name, expected in (("label", labels), ("instance", instances)):
            attr = obj.data.attributes[name]
            assert (attr.domain, attr.data_type) == ('POINT', 'INT'), name
            assert np.array_equal(attribute(obj.data, name), expected), name
        offset = np.array(obj["semcollapse_offset"])
        assert np.array_equal(offset, np.round(offset)) and np.abs(world(obj)).max() < 100  # drawable
        assert np.abs(true_world(obj) - points).max() < 1e-5, np.abs(true_world(obj) - points).max()

        colours = obj.data.attributes["class_color"]
        assert (colours.domain, colours.data_type) == ('POINT', 'FLOAT_COLOR')
        rgba = np.empty(len(points) * 4, np.float32)
        colours.data.foreach_get("color", rgba)
        rgba = rgba.reshape(-1, 4)
        building = np.array(sc.ClassTable.asprs().lookup(6)[1]) / 255
        linear = np.where(building <= 0.04045, building / 12.92, ((building + 0.055) / 1.055) ** 2.4)
        assert np.allclose(rgba[labels == 6][:, :3], linear, atol=1e-6)
        assert len(np.unique(rgba, axis=0)) == 2

        bpy.ops.semcollapse.import_mesh(filepath={str(tmp_path / "ground.ply")!r})
        mesh_obj = bpy.context.active_object
        assert np.array_equal(np.array(mesh_obj["semcollapse_offset"]), offset)  # the scene's one offset
        assert np.abs(true_world(mesh_obj) - vertices).max() < 1e-5
        mesh_obj.data.attributes.new("semantic_label", 'INT', 'FACE')
        bpy.ops.semcollapse.export_mesh(filepath={str(tmp_path / "out.ply")!r})
        exported = sc.read_mesh({str(tmp_path / "out.ply")!r})
        assert np.abs(exported.vertices - vertices).max() < 1e-5

        # glTF: the scene's origin goes into the file's georeference, with the exporter's local origin.
        bpy.ops.export_scene.gltf(filepath={str(tmp_path / "out.glb")!r}, export_format='GLB')
        from inputs import read_glb
        gltf, _ = read_glb({str(tmp_path / "out.glb")!r})
        node = next(n for n in gltf["nodes"] if n["name"] == mesh_obj.name)
        x, y, z = node.get("translation", (0, 0, 0))
        placed = np.array(gltf["scenes"][0]["extras"]["georeference"]["origin"]) + (x, -z, y)  # y-up to z-up
        assert np.abs(placed - (np.array(mesh_obj.location) + offset)).max() < 1e-6, placed
    """)


def test_label_share_and_point_counts_survive_import_and_export(blender, tmp_path):
    """The PLY face properties label_share and point_count become face attributes and back."""
    blender.script(f"""
        import numpy as np
        from bpy_scene import attribute, empty_scene
        empty_scene()
        vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=float)
        faces = np.array([[0, 1, 2], [1, 3, 2]], dtype=np.int32)
        sc.write_mesh({str(tmp_path / "in.ply")!r}, vertices, faces, [2, 6],
                      face_label_share=[0.75, np.nan], face_point_counts=[4, 0])
        bpy.ops.semcollapse.import_mesh(filepath={str(tmp_path / "in.ply")!r})
        mesh = bpy.context.active_object.data
        support = mesh.attributes["label_share"]
        assert (support.domain, support.data_type) == ('FACE', 'FLOAT')
        values = np.empty(2, np.float32)
        support.data.foreach_get("value", values)
        assert values.tolist() == [0.75, 0.0]  # no point: 0 in Blender, which turns NaN into 0
        assert attribute(mesh, "point_count").tolist() == [4, 0]
        bpy.ops.semcollapse.export_mesh(filepath={str(tmp_path / "out.ply")!r})
        back = sc.read_mesh({str(tmp_path / "out.ply")!r})
        assert back.face_labels.tolist() == [2, 6] and back.face_point_counts.tolist() == [4, 0]
        assert back.face_label_share[0] == 0.75 and np.isnan(back.face_label_share[1])
    """)


def test_import_las_points(blender, tmp_path):
    _, _, points, labels, _ = grid(points=500, offset=GEO)
    write_las(tmp_path / "cloud.las", points, labels)
    blender.script(f"""
        import numpy as np
        from bpy_scene import attribute, true_world
        from inputs import grid
        _, _, points, labels, _ = grid(points=500, offset={GEO})
        bpy.ops.semcollapse.import_points(filepath={str(tmp_path / "cloud.las")!r})
        obj = bpy.context.active_object
        assert len(obj.data.vertices) == 500 and not obj.data.polygons
        assert np.array_equal(attribute(obj.data, "label"), labels)
        assert np.abs(true_world(obj) - points).max() < 1e-3  # the LAS scale
        try:
            bpy.ops.semcollapse.import_points(filepath={str(tmp_path / "missing.las")!r})
            raise AssertionError("a missing file was imported")
        except RuntimeError as error:
            assert "Cannot read point cloud" in str(error), error
    """)


SCENES = {
    # The bundled example through the importers, stopped at an edge count (a short run: what
    # matters here is the real files, not how far the collapse goes).
    "example": """
        mesh_obj, cloud = import_example()
        config.target_edges, config.target_ratio = 29000, 0
    """,
    # Quads made by Blender, a cloud from numpy, both moved: exercises triangulation and transforms.
    "grid": """
        mesh_obj, cloud = labeled_grid(offset=(3.0, -2.0, 1.0))
        config.target_ratio = 0.2
    """,
}


@pytest.mark.parametrize("scene", SCENES)
def test_simplify_matches_library(blender, request, scene):
    if scene == "example":
        request.getfixturevalue("example")
    proc = blender.script("""
        import numpy as np
        from bpy_scene import attribute, empty_scene, import_example, labeled_grid, loop_triangles, true_world
        empty_scene()
        config = bpy.context.scene.semcollapse
    """ + SCENES[scene] + """
        # One candidate each: the operator must find them without being told.
        assert config.mesh_object is None and config.points_object is None
        assert bpy.ops.semcollapse.simplify() == {'FINISHED'}
        obj = bpy.context.active_object

        expected = sc.simplify(true_world(mesh_obj), loop_triangles(mesh_obj.data), true_world(cloud),
                               attribute(cloud.data, "label"), instances=attribute(cloud.data, "instance"),
                               target_edges=config.target_edges or None,
                               target_ratio=0.2 if config.target_ratio else None, params=sc.Params())
        mesh = obj.data
        assert obj.name == mesh_obj.name + " structured" and obj.select_get()
        assert len(mesh.polygons) == len(expected.faces)
        assert np.array_equal(attribute(mesh, "semantic_label"), expected.face_labels)
        assert np.array_equal(attribute(mesh, "instance_id"), expected.face_instances)
        assert np.abs(true_world(obj) - expected.vertices).max() < 1e-4
        assert mesh.attributes["semantic_label"].domain == 'FACE'
        assert np.array_equal(attribute(mesh, "point_count"), expected.face_point_counts)
        support = np.empty(len(mesh.polygons), np.float32)
        mesh.attributes["label_share"].data.foreach_get("value", support)
        assert mesh.attributes["label_share"].domain == 'FACE'
        assert np.array_equal(support, np.nan_to_num(expected.face_label_share, nan=0.0))

        table = sc.ClassTable.asprs()
        present = np.unique(expected.face_labels)
        assert [m.name for m in mesh.materials] == [table.lookup(int(l))[0] for l in present]
        indices = np.empty(len(mesh.polygons), np.int32)
        mesh.polygons.foreach_get("material_index", indices)
        assert np.array_equal(present[indices], expected.face_labels)
        for material, label in zip(mesh.materials, present):
            srgb = np.array(table.lookup(int(label))[1]) / 255
            linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
            assert np.allclose(material.diffuse_color, [*linear, 1], atol=1e-6), material.name

        assert mesh_obj.name in bpy.data.objects and mesh_obj.hide_get() and mesh_obj.hide_render
    """)
    report = re.search(r"Info: '.* structured': (\d+) faces from (\d+).*, ([\d.]+) % wrong points", proc.stdout)
    assert report, proc.stdout[-3000:]
    assert re.search(r"semcollapse: \w+ \d+%", proc.stdout)  # background runs print progress lines
    if scene == "grid":
        assert "400 quads/n-gons triangulated" in proc.stdout


def test_bad_input_is_reported(blender):
    blender.script("""
        import numpy as np
        from bpy_scene import empty_scene, expect_error, labeled_grid

        config = bpy.context.scene.semcollapse
        empty_scene()
        expect_error("Pick the mesh in the Semantic panel: the scene has none")
        mesh_obj, cloud = labeled_grid()
        config.target_ratio = 0.5

        camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
        config.points_object = camera  # Python bypasses the picker's poll: the operator checks again
        expect_error("'Camera' is a camera object, not a point cloud")
        config.points_object = mesh_obj
        expect_error("'grid' is not a point cloud")
        config.points_object = cloud

        config.mesh_object = bpy.data.objects.new("empty mesh", bpy.data.meshes.new("empty mesh"))
        expect_error("'empty mesh' has no faces to simplify")
        config.mesh_object = mesh_obj

        cloud.location.x += 1000
        expect_error("does not overlap mesh 'grid'")
        cloud.location.x -= 1000

        config.target_ratio = 0
        expect_error("Set a target")
        config.target_edges = 1200  # the triangulated 20 x 20 grid has 1240 edges
        bpy.ops.semcollapse.simplify()
        bpy.data.objects.remove(bpy.data.objects["grid structured"])
        mesh_obj.hide_set(False)
        config.target_edges = 1240
        expect_error("The target keeps the whole mesh ('grid' has 1240 edges and 800 triangles)")
        config.target_edges, config.target_ratio = 0, 0.5

        config.classes, config.classes_file = "file", "/nonexistent/classes.json"
        expect_error("Classes: cannot read the class table JSON file /nonexistent/classes.json")
        config.classes = "asprs"

        config.lambda1 = -1
        expect_error("lambda1")
        bpy.ops.semcollapse.reset_params()

        for name in ("label", "instance"):
            cloud.data.attributes.remove(cloud.data.attributes[name])
        expect_error("has no INT or FLOAT point attribute")
    """)


def test_edit_mode_modifiers_selection_and_reruns(blender):
    blender.script("""
        import numpy as np
        from bpy_scene import empty_scene, labeled_grid, true_world
        empty_scene()
        other, other_cloud = labeled_grid(cells=6, points=10)  # a second mesh and cloud: the selection decides
        other.name, other_cloud.name = "other", "other cloud"
        mesh_obj, cloud = labeled_grid(cells=10, points=1500)
        config = bpy.context.scene.semcollapse
        config.target_ratio = 0.5

        # Edits still in Edit Mode count, and the source leaves Edit Mode.
        bpy.context.view_layer.objects.active = mesh_obj
        for obj in bpy.context.scene.objects:
            obj.select_set(obj in (mesh_obj, cloud))
        bpy.ops.object.mode_set(mode='EDIT')
        bpy.ops.mesh.select_all(action='SELECT')
        bpy.ops.transform.translate(value=(0, 0, 0.05))
        assert bpy.ops.semcollapse.simplify() == {'FINISHED'}
        result = bpy.context.active_object
        assert result.name == "grid structured" and mesh_obj.mode == 'OBJECT'
        assert abs(true_world(result)[:, 2].mean() - true_world(mesh_obj)[:, 2].mean()) < 0.02
        assert true_world(mesh_obj)[:, 2].max() > 0.3  # the move reached the mesh: the grid's top is 0.3
        run = result["semcollapse_run"]
        assert run["input_faces"] == 200 and run["seconds"] > 0

        # Modifiers apply by default; a re-run replaces the previous result.
        config.points_object = cloud  # the run selected its result only
        mesh_obj.hide_set(False)
        bpy.context.view_layer.objects.active = mesh_obj
        mesh_obj.modifiers.new("more", 'SUBSURF').levels = 1
        assert bpy.ops.semcollapse.simplify() == {'FINISHED'}
        results = [o for o in bpy.data.objects if o.get("semcollapse_source") == "grid"]
        assert len(results) == 1 and results[0]["semcollapse_run"]["input_faces"] == 800
        assert "grid structured" in bpy.data.objects and "grid structured.001" not in bpy.data.objects

        # Without modifiers, and keeping the previous result.
        mesh_obj.hide_set(False)
        bpy.context.view_layer.objects.active = mesh_obj
        config.apply_modifiers, config.keep_previous = False, True
        assert bpy.ops.semcollapse.simplify() == {'FINISHED'}
        results = [o for o in bpy.data.objects if o.get("semcollapse_source") == "grid"]
        assert sorted(r["semcollapse_run"]["input_faces"] for r in results) == [200, 800]
    """)


def test_preferences_give_scene_defaults(blender):
    blender.script("""
        prefs = bpy.context.preferences.addons[ADDON].preferences
        prefs.target_ratio, prefs.classes, prefs.keep_previous = 0.25, "sum", True
        bpy.ops.wm.read_homefile(use_empty=True)  # a loaded file: its scene takes the defaults
        config = bpy.context.scene.semcollapse
        assert (round(config.target_ratio, 6), config.classes, config.keep_previous) == (0.25, "sum", True)
        assert addon("preferences").DOC_URL.endswith("docs/blender.md")
    """)


def test_cancel_leaves_scene_unchanged(blender):
    blender.script("""
        from bpy_scene import Reports, empty_scene, labeled_grid, snapshot
        read, Worker, finish = addon("scene_inputs").read, addon("worker").Worker, addon("write_back").finish
        empty_scene()
        labeled_grid(cells=80, points=20000)
        bpy.context.scene.semcollapse.target_ratio = 0.05
        before = snapshot()
        job = Worker(read(bpy.context))
        job.start()  # as the modal operator does
        job.cancel()  # as Esc or the Cancel button do
        job.thread.join(60)
        assert not job.running and job.result is None and job.error is None
        reports = Reports()
        assert finish(bpy.context, job, reports) == {'CANCELLED'}
        assert reports.lines == [('WARNING', "Simplification cancelled: the scene is unchanged")], reports.lines
        assert snapshot() == before
    """)


def test_presets_defaults_and_attribute_choice(blender):
    blender.script("""
        import numpy as np
        from bpy_scene import empty_scene, labeled_grid
        mapping, choice = addon("param_mapping"), addon("attribute_choice")
        targets = {"target_edges", "target_ratio", "max_cost"}
        assert set(mapping.PARAM_NAMES) | targets == set(sc.Params._fields)  # every parameter is shown
        config = bpy.context.scene.semcollapse
        config.target_edges, config.target_ratio, config.max_cost = 500, 0.1, 0

        def expected(params):
            params.target_edges, params.target_ratio = 500, 0.1
            return params

        # Single-precision properties still give the library's exact values back.
        assert mapping.params_from(config) == expected(sc.Params())
        for name in sc.preset_names():
            bpy.ops.semcollapse.load_preset(preset=name)
            assert mapping.params_from(config) == expected(sc.Params.preset(name)), name
        bpy.ops.semcollapse.reset_params()
        assert mapping.params_from(config) == expected(sc.Params())

        empty_scene()
        mesh_obj, cloud = labeled_grid()
        attributes = cloud.data.attributes
        attributes.new("intensity", 'FLOAT', 'POINT')
        attributes.new("colour", 'FLOAT_COLOR', 'POINT')  # not a candidate
        assert sorted(choice.point_attributes(cloud)) == ["instance", "intensity", "label"]
        assert choice.attributes(bpy.context) == ("label", "instance")
        config.label_attribute = "intensity"
        config.instance_attribute = "NONE"
        assert choice.attributes(bpy.context) == ("intensity", None)
        attributes.remove(attributes["label"])  # the choice is kept by name
        assert choice.attributes(bpy.context) == ("intensity", None)
    """)
