# functional suite: press — a spring-loaded push button fixed to the table
apiVersion: maniskill/v1
kind: Scene
description: "functional suite: press the push button"
tasks:
  - press the push button
objects:
  - object: push_button
  - object: yellow_lego
success:
- {task: press the push button, predicate: button_pressed, object: push_button}
