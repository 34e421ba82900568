"""Which objects are the mesh and the point cloud: what each can be, and the one an empty picker
stands for."""


def is_surface(obj):
    """A mesh object with faces: what can be simplified."""
    return obj is not None and obj.type == 'MESH' and len(obj.data.polygons) > 0


def is_cloud(obj):
    """A vertex-only mesh object: how point clouds live in Blender 3.4."""
    me = obj.data if obj is not None and obj.type == 'MESH' else None
    return me is not None and len(me.vertices) > 0 and not me.edges and not me.polygons


def candidates(context, test):
    """The objects test accepts that an empty picker stands for: the active one, else the selected
    ones, else all of the scene's."""
    active = context.view_layer.objects.active
    if test(active):
        return [active]
    return [o for o in context.selected_objects if test(o)] or [o for o in context.scene.objects if test(o)]


def chosen(context, prop, test):
    """The object picked in scene.semcollapse.<prop>, or else the only candidate (None if 0 or several)."""
    obj = getattr(context.scene.semcollapse, prop)
    if obj is not None:
        return obj
    found = candidates(context, test)
    return found[0] if len(found) == 1 else None
