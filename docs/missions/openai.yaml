# The rain mission planned by a model behind an OpenAI-compatible server (llama.cpp server, vLLM,
# Ollama...). The API key, if the server needs one, comes from $VLNAV_OPENAI_API_KEY: never put
# secrets in a mission file (it is copied into every run folder's run.json).
name: apt1-rain-openai
instruction: "Today's weather report indicates rain. Help Rob find an umbrella, an appropriate jacket, and shoes."
world:
  sim: {scene: apartment_1, seed: 0}
reasoner:
  kind: openai
  base_url: http://127.0.0.1:8080/v1
  model: qwen2.5-vl-7b-instruct
  timeout_s: 60
time_budget_s: 900
viz: rerun
targets: [umbrella, rain jacket, rain boots]
