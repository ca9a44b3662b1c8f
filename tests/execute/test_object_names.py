"""Object names resolve to scene instances by the library's names, colours and groups."""

import pytest

from maniskill.execute.object_names import AmbiguousObject, SceneObjects, UnknownObject
from maniskill.sim.objects.object_library import load_object_library


@pytest.fixture(scope="module")
def scene() -> SceneObjects:
    library = load_object_library()
    ids = ("red_lego", "black_cup", "red_paper_cup", "brown_box", "penguin")
    return SceneObjects("probe", {i: library.get(i) for i in ids})


@pytest.mark.parametrize(("name", "ident"), [
    ("red lego", "red_lego"), ("the red lego", "red_lego"), ("lego", "red_lego"),
    ("black cup", "black_cup"), ("box", "brown_box"), ("the brown box", "brown_box"),
    ("toy", "penguin"), ("paper cup", "red_paper_cup"),
])
def test_names_resolve_to_their_instance(scene: SceneObjects, name: str, ident: str) -> None:
    assert scene.resolve(name) == ident


def test_an_ambiguous_name_lists_the_candidates(scene: SceneObjects) -> None:
    with pytest.raises(AmbiguousObject) as caught:
        scene.resolve("cup")
    assert str(caught.value) == ("'cup' could be any of black_cup, red_paper_cup in scene "
                                 "'probe'; name one of them")


def test_an_unknown_name_lists_the_scene_objects(scene: SceneObjects) -> None:
    with pytest.raises(UnknownObject) as caught:
        scene.resolve("blue lego")
    assert str(caught.value) == ("no object 'blue lego' in scene 'probe'; its objects: "
                                 "black_cup, brown_box, penguin, red_lego, red_paper_cup")
