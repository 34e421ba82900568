"""The add-on against what a scene can hold: unusable objects, NaN coordinates and
attributes, magnitudes the core refuses, and objects deleted while a run is going.
Each case must end in a clear report with the scene unchanged, never a traceback."""


def test_bad_objects_and_values_are_reported(blender):
    blender.script("""
        import math
        import numpy as np
        from bpy_scene import empty_scene, expect_error, labeled_grid

        config = bpy.context.scene.semcollapse
        empty_scene()
        mesh_obj, cloud = labeled_grid()
        config.mesh_object, config.points_object, config.target_ratio = mesh_obj, cloud, 0.5

        empty = bpy.data.objects.new("Empty", None)
        bpy.context.scene.collection.objects.link(empty)
        config.points_object = empty
        expect_error("'Empty' is a empty object")
        config.mesh_object, config.points_object = cloud, cloud
        expect_error("'cloud' has no faces to simplify")
        config.mesh_object, config.points_object = mesh_obj, cloud

        # A point with a NaN coordinate: named, not taken for a cloud elsewhere.
        co = cloud.data.vertices[5].co.copy()
        cloud.data.vertices[5].co = (math.nan, 0, 0)
        expect_error("points: row 5 is not finite")
        cloud.data.vertices[5].co = co
        # A mesh vertex far beyond what the core accepts (but within float range).
        co = mesh_obj.data.vertices[7].co.copy()
        mesh_obj.data.vertices[7].co = (0, 0, 1e30)
        expect_error("mesh vertex 7 has a coordinate beyond 1e+15")
        mesh_obj.data.vertices[7].co = co

        # Labels from a FLOAT attribute holding NaN, or values no integer holds.
        labels = cloud.data.attributes.new("float_label", 'FLOAT', 'POINT')
        values = np.ones(len(cloud.data.vertices), np.float32)
        values[3] = math.nan
        labels.data.foreach_set("value", values)
        config.label_attribute = "float_label"
        expect_error("'float_label' has 1 value that is no integer label")
        values[3], values[4] = 2, 1e20
        labels.data.foreach_set("value", values)
        expect_error("'float_label' has 1 value that is no integer label")
        values[4] = 2
        labels.data.foreach_set("value", values)
        assert bpy.ops.semcollapse.simplify() == {'FINISHED'}
    """)


def test_objects_deleted_during_a_run(blender):
    blender.script("""
        from bpy_scene import Reports, empty_scene, labeled_grid
        read, Worker, finish = addon("scene_inputs").read, addon("worker").Worker, addon("write_back").finish

        def run(delete):
            empty_scene()
            mesh_obj, cloud = labeled_grid(cells=60, points=20000)
            bpy.context.scene.semcollapse.target_ratio = 0.1
            job = Worker(read(bpy.context))
            job.start()  # as the modal operator does
            delete(mesh_obj, cloud)  # while the worker runs: it holds copies only
            job.thread.join(120)
            assert not job.running
            reports = Reports()
            return finish(bpy.context, job, reports), reports.lines

        def both(mesh_obj, cloud):
            mesh_data, cloud_data = mesh_obj.data, cloud.data
            bpy.data.objects.remove(mesh_obj)
            bpy.data.objects.remove(cloud)
            bpy.data.meshes.remove(mesh_data)
            bpy.data.meshes.remove(cloud_data)

        result, lines = run(both)
        assert result == {'CANCELLED'}, (result, lines)
        assert lines == [('ERROR', "Mesh 'grid' was removed during the simplification")], lines
        assert "grid" not in bpy.data.objects

        result, lines = run(lambda mesh_obj, cloud: bpy.data.objects.remove(cloud))
        assert result == {'FINISHED'}, (result, lines)
        assert [o.name for o in bpy.data.objects] == ["grid", "grid structured"]
    """)
