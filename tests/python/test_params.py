import math

import pytest

import semcollapse as sc

PAPER = dict(alpha=2, beta=1, gamma=0.01, delta=0.01, lambda1=10, lambda2=1, lambda3=10, lambda4=1, lambda5=1e-5,
             lambda6=1, lambda7=0.01, svm_c=1e5)


def test_defaults_are_the_papers():
    params = sc.Params()
    assert {name: getattr(params, name) for name in PAPER} == PAPER
    assert params.min_occupancy == 0.1
    assert params.boundaries == "label"
    assert params.target_edges == 0 and params.target_ratio == 0 and math.isinf(params.max_cost)


def test_overrides_and_repr_list_every_field():
    params = sc.Params(lambda6=0, boundaries="both", target_edges=500, use_point_cloud=False)
    assert (params.lambda6, params.boundaries, params.target_edges, params.use_point_cloud) == (0, "both", 500, False)
    text = repr(params)
    assert text.startswith("Params(") and "boundaries='both'" in text and "target_edges=500" in text
    assert all(f"{name}=" in text for name in params.as_dict())
    assert params.as_dict()["lambda1"] == 10


def test_copy_is_independent_and_equal():
    params = sc.Params(alpha=3)
    copy = params.copy()
    assert copy == params
    copy.alpha = 4
    assert params.alpha == 3 and copy != params


def test_unknown_keyword_is_type_error_with_hint():
    with pytest.raises(TypeError, match="unexpected keyword argument 'lamda1'.*'lambda1'"):
        sc.Params(lamda1=2)


def test_unknown_attribute_is_refused():
    params = sc.Params()
    with pytest.raises(AttributeError):
        params.lamda1 = 2


@pytest.mark.parametrize("name, value", [("edge_point_neighbours", 2.5), ("alpha", "big"), ("target_edges", -1)])
def test_wrong_type_is_type_error(name, value):
    with pytest.raises(TypeError, match=f"Params.{name}"):
        sc.Params(**{name: value})


def test_bad_boundaries_is_value_error():
    with pytest.raises(ValueError, match="'label', 'instance' or 'both'"):
        sc.Params(boundaries="labels")


@pytest.mark.parametrize("name, value, message", [
    ("lambda1", -1.0, "lambda1"),
    ("point_fraction", 0.0, "point_fraction"),
    ("surface_band", -1.0, "surface_band"),
    ("max_fold_angle", 200.0, "max_fold_angle"),
])
def test_out_of_range_value_is_value_error_at_validate(name, value, message):
    params = sc.Params(target_edges=10, **{name: value})
    with pytest.raises(ValueError, match=message):
        params.validate()


def test_validate_requires_a_stopping_criterion():
    with pytest.raises(ValueError, match="stopping criterion"):
        sc.Params().validate()
    sc.Params(target_ratio=0.5).validate()


def test_presets_are_table_1_urban_and_lidar():
    assert sc.preset_names() == ["complete", "without_point_cloud", "without_segmentation_placement",
                                 "without_direct_search", "without_initial_division", "without_edge_points", "urban",
                                 "lidar"]
    urban, paper = sc.Params.preset("urban"), sc.Params()
    assert (urban.beta, urban.gamma, urban.occupancy) == (paper.beta / 1000, paper.gamma / 1000, "poisson")
    changed = ("beta", "gamma", "occupancy")
    assert {k: v for k, v in urban.as_dict().items() if k not in changed} == \
        {k: v for k, v in paper.as_dict().items() if k not in changed}
    assert sc.Params.preset("complete") == sc.Params()
    no_cloud = sc.Params.preset("without_point_cloud")
    assert isinstance(no_cloud, sc.Params)
    assert (no_cloud.lambda6, no_cloud.lambda7, no_cloud.alpha, no_cloud.beta, no_cloud.gamma,
            no_cloud.delta, no_cloud.use_point_cloud) == (0, 0, 0, 0, 0, 1, False)
    placement = sc.Params.preset("without_segmentation_placement")
    assert (placement.lambda6, placement.lambda7) == (0, 0)
    assert not sc.Params.preset("without_direct_search").direct_search
    assert not sc.Params.preset("without_initial_division").initial_division
    assert not sc.Params.preset("without_edge_points").edge_points
    lidar = sc.Params.preset("lidar")
    changed = {"segmentation_placement": False, "lambda6": 0, "lambda7": 0, "initial_division": False,
               "beta": 3 * paper.beta, "min_occupancy": 0}
    assert {k: v for k, v in lidar.as_dict().items() if k in changed} == changed
    assert {k: v for k, v in lidar.as_dict().items() if k not in changed} == \
        {k: v for k, v in paper.as_dict().items() if k not in changed}


def test_unknown_preset_is_value_error():
    with pytest.raises(ValueError, match="unknown preset 'fast'"):
        sc.Params.preset("fast")
    with pytest.raises(ValueError, match="unknown preset 'fast'"):
        sc.preset_description("fast")


def test_every_preset_describes_itself():
    assert sc.preset_description("without_point_cloud") == "Table 1 row 'without point cloud'"
    assert "cities in metres" in sc.preset_description("urban")
    assert "airborne LiDAR" in sc.preset_description("lidar")
    assert all(sc.preset_description(name) for name in sc.preset_names())
