openapi: 3.1.0
info:
  title: gripmap
  description: 'Maps of Achievable Performance (MAP) and handling surfaces of race cars: steady-state cornering of a double-track model over a grid of speeds and steer angles. SI units everywhere; angles in degrees where the name ends in `_deg`.'
  license:
    name: MIT
  version: 0.1.0
paths:
  /healthz:
    get:
      tags:
      - service
      summary: |-
        Status, version and the compute pool's counters. Never touches the pool, so it
        answers at once however busy the solvers are.
      operationId: healthz
      responses:
        '200':
          description: The service is up
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
  /v1/compare:
    post:
      tags:
      - maps
      summary: |-
        Several set-ups, or one car in several conditions (power-off, steady, power-on),
        on one grid: every entry's MAP and, per speed, the difference of each other entry's
        limit ã_y and curvature gain to the first entry's. An entry may name a saved
        version (`"saved": "name@3"`), fetched once per distinct address; its MAP's
        provenance names it.
      operationId: post_compare
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CompareBody'
        required: true
      responses:
        '200':
          description: The comparison
          headers:
            X-Gripmap-Cache:
              schema:
                $ref: '#/components/schemas/CacheStatus'
              description: Whether the answer came from the cache of answers naming saved versions
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CompareResponse'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/compare/stream:
    post:
      tags:
      - maps
      summary: |-
        The comparison as NDJSON: progress over all entries' lines, then `{"result": …}`
        (the body of `/v1/compare`) or `{"error": …}`.
      operationId: post_compare_stream
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CompareBody'
        required: true
      responses:
        '200':
          description: NDJSON lines
          content:
            application/x-ndjson:
              schema:
                $ref: '#/components/schemas/StreamLine'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/frequency-response:
    post:
      tags:
      - maps
      summary: |-
        The steady-state frequency response of yaw rate, lateral acceleration (v̇ + u r)
        and β to the steering-wheel angle δ_v at an operating point, from the
        housing-speed (default) or constant-speed linearisation of model.md section 13:
        gains per radian of δ_v, phases in degrees.
      operationId: post_frequency_response
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/FrequencyResponseBody'
        required: true
      responses:
        '200':
          description: Gain and phase over frequency
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/FrequencyResponseWithProvenance'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `beyond_limit`: `/v1/solve` (or the starting point of `/v1/simulate`, `/v1/frequency-response`) past the line''s limit (the limit in the message); `no_solution`: no steady state on the primary branch (`/v1/solve`, the starting point of `/v1/simulate` or `/v1/frequency-response`), or a simulation could not continue'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/kinematics:
    post:
      tags:
      - analysis
      summary: |-
        Math channels of telemetry: lateral speed, slip angle, the velocity centre C, speed,
        tangential and normal accelerations, path radius, ṙ (given or estimated by a local
        quadratic fit), the acceleration centre K, the acceleration of C, x_N (with mass and
        yaw inertia) and the trajectory of G. The body is JSON (columns as arrays, options
        as members) or `text/csv` (a header naming the columns, options in the query
        string), up to 32 MiB. Undefined values are null. `Accept: text/csv` answers CSV.
      operationId: post_kinematics
      parameters:
      - name: mass
        in: query
        description: 'CSV uploads: mass m, kg, for x_N.'
        required: false
        schema:
          type: number
          format: double
          maximum: 5000
          exclusiveMinimum: 0
      - name: yaw_inertia
        in: query
        description: 'CSV uploads: yaw inertia J_z, kg m², for x_N.'
        required: false
        schema:
          type: number
          format: double
          maximum: 100000
          exclusiveMinimum: 0
      - name: r_dot_window_s
        in: query
        description: 'CSV uploads: window of the ṙ estimate, s (default 0.1).'
        required: false
        schema:
          type: number
          format: double
          maximum: 10
          exclusiveMinimum: 0
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/KinematicsBody'
          text/csv:
            schema:
              type: string
            example: |
              t,u,beta_hat_deg,r,ax,ay
              0,20,0,0.5,0,10
              0.01,20,0,0.5,0,10
        required: true
      responses:
        '200':
          description: 'The channels: columnar JSON, or with `Accept: text/csv` CSV (a header row naming the channels, one row per sample, undefined cells empty)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Channels'
            text/csv:
              schema:
                type: string
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `malformed_csv`: the CSV upload is not UTF-8 or not CSV; `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `output_too_large`: the answer would have more values than allowed'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/limits:
    get:
      tags:
      - service
      summary: |-
        The limits of this server (they depend on its options): solves per request, body
        and upload sizes, entries of a comparison.
      operationId: limits
      responses:
        '200':
          description: The limits
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Limits'
        '403':
          description: '`host_not_allowed`: the `Host` header is not allowed (`--allowed-host`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/map:
    post:
      tags:
      - maps
      summary: |-
        The whole MAP as one JSON body: constant-speed lines (each with its limit and why
        it ends), constant-steer and constant-ã_y lines (columnar points), the handling
        surface, the physical-grip read-off, counts and provenance. The car may be a
        saved version of the set-up library (`"saved": "name@3"`; with tokens in the
        library that needs a bearer token of role `read`); its provenance then names it.
      operationId: post_map
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MapBody'
        required: true
      responses:
        '200':
          description: The MAP
          headers:
            X-Gripmap-Cache:
              schema:
                $ref: '#/components/schemas/CacheStatus'
              description: Whether the answer came from the cache of answers naming saved versions
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/MapResponse'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/map/stream:
    post:
      tags:
      - maps
      summary: |-
        The MAP as NDJSON: `{"progress": {"done", "total"}}` lines as speed lines finish,
        then one `{"result": …}` (the body of `/v1/map`) or `{"error": …}`. Input errors
        and a full queue are answered before streaming, as by `/v1/map`.
      operationId: post_map_stream
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MapBody'
        required: true
      responses:
        '200':
          description: NDJSON lines
          content:
            application/x-ndjson:
              schema:
                $ref: '#/components/schemas/StreamLine'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/presets:
    get:
      tags:
      - presets
      summary: 'The built-in cars: id, name and a one-line description.'
      operationId: list
      responses:
        '200':
          description: The presets
          content:
            application/json:
              schema:
                type: array
                items:
                  $ref: '#/components/schemas/PresetSummary'
  /v1/presets/{id}:
    get:
      tags:
      - presets
      summary: 'One built-in car: its set-up (every field given) and its default grid.'
      operationId: get
      parameters:
      - name: id
        in: path
        description: 'Preset id: formula, gp2, fsae or road'
        required: true
        schema:
          type: string
          enum:
          - formula
          - gp2
          - fsae
          - road
          - formula-mf
          - gp2-mf
          - fsae-mf
      responses:
        '200':
          description: The preset
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PresetDetail'
        '400':
          description: '`invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`host_not_allowed`: the `Host` header is not allowed (`--allowed-host`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/presets/{id}/map:
    get:
      tags:
      - maps
      summary: |-
        The MAP of a built-in car on its default grid (`GET /v1/presets/{id}`'s `grid`):
        the answer of `POST /v1/map` to `{"preset": id}` (with `points`, to
        `{"preset": id, "points": [...]}`). Computed at the first request and kept: later
        ones cost no solve (`X-Gripmap-Cache: hit`) and carry the first computation's
        `stats.time_ms`. In brotli when the client accepts it; `If-None-Match` with its
        `ETag` answers 304.
      operationId: get_preset_map
      parameters:
      - name: id
        in: path
        description: 'Preset id: formula, gp2, fsae or road'
        required: true
        schema:
          type: string
      - name: points
        in: query
        description: |-
          The point quantities the lines' columns carry, comma-separated (as the MAP
          body's `points`); default every one. Kept from request to request with every
          quantity and with the page's figures'
          (`u,delta_deg,rho,beta_deg,ay,l_over_r,handling_deg,n_d,stable,handling_ay`,
          in any order), computed at each request for any other choice.
        required: false
        schema:
          type: string
          pattern: ^(?:u|delta_deg|steering_wheel_deg|r|v|beta_deg|rho|radius|ay|ax|l_over_r|handling_deg|omega_h|delta_omega|n_x|n_d|n_f|alpha1_deg|alpha2_deg|drive_force|wheel_lift|tire_outside_range|residual|stable|eig1_re|eig1_im|eig2_re|eig2_im|rho_ay|rho_delta_v|beta_ay|beta_delta_v|handling_ay|handling_lrho)(?:,(?:u|delta_deg|steering_wheel_deg|r|v|beta_deg|rho|radius|ay|ax|l_over_r|handling_deg|omega_h|delta_omega|n_x|n_d|n_f|alpha1_deg|alpha2_deg|drive_force|wheel_lift|tire_outside_range|residual|stable|eig1_re|eig1_im|eig2_re|eig2_im|rho_ay|rho_delta_v|beta_ay|beta_delta_v|handling_ay|handling_lrho))*$
      responses:
        '200':
          description: The MAP, as `POST /v1/map` answers it
          headers:
            ETag:
              schema:
                type: string
              description: A strong tag of the answer's bytes
            X-Gripmap-Cache:
              schema:
                $ref: '#/components/schemas/CacheStatus'
              description: '`hit` when kept from an earlier request'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/MapResponse'
        '304':
          description: The answer is the one tagged by `If-None-Match`
        '400':
          description: '`invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`host_not_allowed`: the `Host` header is not allowed (`--allowed-host`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/sensitivity:
    post:
      tags:
      - maps
      summary: '`POST /v1/sensitivity`: the body parsed, validated and computed on the pool.'
      operationId: post_sensitivity
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SensitivityBody'
        required: true
      responses:
        '200':
          description: The sensitivities
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SensitivityAnswerWithProvenance'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/setup/analyze:
    post:
      tags:
      - analysis
      summary: |-
        Static and aerodynamic axle loads and balance per speed, roll stiffnesses (also
        with rigid tyres), the no-roll axis height, the load-transfer coefficients ξ_ij and,
        for a lateral acceleration or force, the roll angles and lateral load transfers with
        their split into link and spring parts.
      operationId: post_analyze
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/AnalyzeBody'
        required: true
      responses:
        '200':
          description: The analysis
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SetUpAnalysisWithProvenance'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`library_unavailable`: the library''s database is not available'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/setups:
    get:
      tags:
      - library
      summary: |-
        The saved set-ups (not the deleted ones), by name regardless of case, filtered by
        tag and name prefix, a page at a time (role `read`).
      operationId: list
      parameters:
      - name: tag
        in: query
        description: Only set-ups with this tag.
        required: false
        schema:
          type:
          - string
          - 'null'
          pattern: ^[A-Za-z0-9._:-]{1,50}$
      - name: prefix
        in: query
        description: Only names starting with this, regardless of case.
        required: false
        schema:
          type: string
      - name: limit
        in: query
        description: Set-ups per page, 1–100; default 100.
        required: false
        schema:
          type:
          - integer
          - 'null'
          format: int32
          maximum: 100
          minimum: 1
      - name: cursor
        in: query
        description: The `next_cursor` of the previous page.
        required: false
        schema:
          type: string
      responses:
        '200':
          description: One page of set-ups
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SetupList'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read; `invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `insufficient_role`: the token''s role is too low for this request; `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/setups/diff:
    post:
      tags:
      - library
      summary: |-
        The fields that differ between two set-ups (role `read`), each a saved version
        (`"name@3"`, `"name"` for the latest) or a set-up object: by JSON path, both values
        and the field's unit.
      operationId: post_diff
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/DiffBody'
        required: true
      responses:
        '200':
          description: The differing fields
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SetupDiff'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read; `invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `insufficient_role`: the token''s role is too low for this request; `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/setups/{name}:
    get:
      tags:
      - library
      summary: The latest version of a set-up, with its `ETag` (role `read`); 410 once deleted.
      operationId: get
      parameters:
      - name: name
        in: path
        description: The set-up's name (any case)
        required: true
        schema:
          type: string
          pattern: ^[A-Za-z0-9._ -]{1,100}$
      responses:
        '200':
          description: The latest version
          headers:
            ETag:
              schema:
                type: string
              description: The version's strong ETag
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SetupVersion'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read; `invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `insufficient_role`: the token''s role is too low for this request; `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
    put:
      tags:
      - library
      summary: |-
        Saves a new version (role `write`): 201 with its `ETag`. Without `If-Match` it
        creates the name (428 if it exists, regardless of case); an existing set-up needs
        `If-Match` with its latest version's ETag (412 with the current version's `ETag`
        when stale, 400 when malformed). The set-up is validated as `/v1/map` validates it
        (422 naming the field, nothing saved) and stored in canonical form (at most 1 MiB).
      operationId: put
      parameters:
      - name: name
        in: path
        description: 1–100 characters of ASCII letters, digits and `-_. `
        required: true
        schema:
          type: string
          pattern: ^[A-Za-z0-9._ -]{1,100}$
      - name: If-Match
        in: header
        description: The latest version's ETag (required once the set-up exists)
        required: false
        schema:
          type: string
          pattern: ^"[1-9][0-9]{0,17}-[0-9a-f]{16}"$
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/PutSetupBody'
        required: true
      responses:
        '201':
          description: The version saved
          headers:
            ETag:
              schema:
                type: string
              description: The new version's strong ETag
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/VersionInfo'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `malformed_if_match`: `If-Match` is not one strong ETag of a version; `unreadable_body`: the request body could not be read; `invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `insufficient_role`: the token''s role is too low for this request; `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '409':
          description: '`setup_deleted`: the set-up was deleted: restore it before saving a version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '412':
          description: '`precondition_failed`: `If-Match` is not the latest version''s ETag (the `ETag` header is the latest''s)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '428':
          description: '`precondition_required`: the set-up exists: saving a version needs `If-Match`'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
    delete:
      tags:
      - library
      summary: |-
        Deletes a set-up (role `admin`): a tombstone, its versions kept; GET then answers
        410, PUT 409, until `POST /v1/setups/{name}/restore`.
      operationId: delete
      parameters:
      - name: name
        in: path
        description: The set-up's name (any case)
        required: true
        schema:
          type: string
          pattern: ^[A-Za-z0-9._ -]{1,100}$
      responses:
        '204':
          description: Deleted
        '400':
          description: '`invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `insufficient_role`: the token''s role is too low for this request; `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`setup_not_found`: no saved set-up has this name'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '409':
          description: '`setup_not_deleted`: the set-up is not deleted'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`library_unavailable`: the library''s database is not available'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/setups/{name}/restore:
    post:
      tags:
      - library
      summary: Undoes a delete (role `admin`); answers the latest version.
      operationId: restore
      parameters:
      - name: name
        in: path
        description: The set-up's name (any case)
        required: true
        schema:
          type: string
          pattern: ^[A-Za-z0-9._ -]{1,100}$
      responses:
        '200':
          description: 'Restored: its latest version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/VersionInfo'
        '400':
          description: '`invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `insufficient_role`: the token''s role is too low for this request; `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`setup_not_found`: no saved set-up has this name'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '409':
          description: '`setup_not_deleted`: the set-up is not deleted'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`library_unavailable`: the library''s database is not available'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/setups/{name}/tags:
    post:
      tags:
      - library
      summary: Adds and removes tags (role `write`); a tag in both lists is removed.
      operationId: tags
      parameters:
      - name: name
        in: path
        description: The set-up's name (any case)
        required: true
        schema:
          type: string
          pattern: ^[A-Za-z0-9._ -]{1,100}$
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TagsBody'
        required: true
      responses:
        '200':
          description: The tags after
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SetupTags'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `malformed_if_match`: `If-Match` is not one strong ETag of a version; `unreadable_body`: the request body could not be read; `invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `insufficient_role`: the token''s role is too low for this request; `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '409':
          description: '`setup_deleted`: the set-up was deleted: restore it before saving a version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '412':
          description: '`precondition_failed`: `If-Match` is not the latest version''s ETag (the `ETag` header is the latest''s)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '428':
          description: '`precondition_required`: the set-up exists: saving a version needs `If-Match`'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/setups/{name}/versions:
    get:
      tags:
      - library
      summary: Every version of a set-up, oldest first, without the set-ups (role `read`).
      operationId: versions
      parameters:
      - name: name
        in: path
        description: The set-up's name (any case)
        required: true
        schema:
          type: string
          pattern: ^[A-Za-z0-9._ -]{1,100}$
      responses:
        '200':
          description: The versions
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/VersionList'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read; `invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `insufficient_role`: the token''s role is too low for this request; `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/setups/{name}/versions/{version}:
    get:
      tags:
      - library
      summary: One version of a set-up, with its `ETag` (role `read`).
      operationId: version
      parameters:
      - name: name
        in: path
        description: The set-up's name (any case)
        required: true
        schema:
          type: string
          pattern: ^[A-Za-z0-9._ -]{1,100}$
      - name: version
        in: path
        description: The version, from 1
        required: true
        schema:
          type: integer
          format: int64
          minimum: 1
      responses:
        '200':
          description: The version
          headers:
            ETag:
              schema:
                type: string
              description: The version's strong ETag
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SetupVersion'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read; `invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `insufficient_role`: the token''s role is too low for this request; `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/simulate:
    post:
      tags:
      - maps
      summary: |-
        Runs a manoeuvre (`ramp_steer`, `step_steer`, `sine_steer` or a `table` of δ and
        optionally ω_h) from the steady state at `initial` by an implicit, adaptive,
        error-controlled integration of the index-1 DAE, and answers the time histories
        at the output step (and at the end time exactly), the trajectory of G and the
        integrator's counts. 422 `beyond_limit`/`no_solution` when the initial steady
        state does not exist, `no_solution` when the integration cannot continue (the car
        leaves the model's domain).
      operationId: post_simulate
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SimulateBody'
        required: true
      responses:
        '200':
          description: The time histories
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SimulationResultWithProvenance'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `beyond_limit`: `/v1/solve` (or the starting point of `/v1/simulate`, `/v1/frequency-response`) past the line''s limit (the limit in the message); `no_solution`: no steady state on the primary branch (`/v1/solve`, the starting point of `/v1/simulate` or `/v1/frequency-response`), or a simulation could not continue'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/solve:
    post:
      tags:
      - maps
      summary: |-
        One steady state on the primary branch (continued from δ = 0) at a speed and a
        steer or lateral acceleration, with every field and the per-wheel loads, slips and
        forces; 422 `beyond_limit` (the limit in the message) past the line's limit.
      operationId: post_solve
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SolveBody'
        required: true
      responses:
        '200':
          description: The steady state
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PointWithProvenance'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `beyond_limit`: `/v1/solve` (or the starting point of `/v1/simulate`, `/v1/frequency-response`) past the line''s limit (the limit in the message); `no_solution`: no steady state on the primary branch (`/v1/solve`, the starting point of `/v1/simulate` or `/v1/frequency-response`), or a simulation could not continue'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/sweep:
    post:
      tags:
      - maps
      summary: |-
        A sweep of one or two set-up fields: for every combination of their values, the
        limit ã_y of each speed line, what kind of limit it is, and where the line loses
        stability. A combination whose set-up breaks a rule carries its `errors`; the
        others are computed.
      operationId: post_sweep
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SweepBody'
        required: true
      responses:
        '200':
          description: The sweep
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SweepResponse'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/sweep/stream:
    post:
      tags:
      - maps
      summary: |-
        The sweep as NDJSON: progress over its lines, then `{"result": …}` (the body of
        `/v1/sweep`) or `{"error": …}`.
      operationId: post_sweep_stream
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SweepBody'
        required: true
      responses:
        '200':
          description: NDJSON lines
          content:
            application/x-ndjson:
              schema:
                $ref: '#/components/schemas/StreamLine'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/tires:
    get:
      tags:
      - tires
      summary: 'The built-in tyres: id, display name, FITTYP, FNOMIN and side of each.'
      operationId: list
      responses:
        '200':
          description: The built-in tyres
          content:
            application/json:
              schema:
                type: array
                items:
                  $ref: '#/components/schemas/TireSummary'
        '403':
          description: '`host_not_allowed`: the `Host` header is not allowed (`--allowed-host`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/tires/curves:
    post:
      tags:
      - tires
      summary: |-
        The curves of a tyre object: F_y(α) and F_x(κ) at each load (default 0.5, 1 and
        1.5 × FNOMIN or `nominal_load`; α over ±ALPMAX or ±15°, κ over KPUMIN–KPUMAX or
        ±0.3), the combined-slip envelope at each load and the peak μ_y against load, at
        zero camber in the tyre's own frame; `pressure` (Pa) overrides the object's.
      operationId: post_curves
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CurvesBody'
        required: true
      responses:
        '200':
          description: The curves
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TireCurves'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/tires/forces:
    post:
      tags:
      - tires
      summary: |-
        F_x, F_y and whether each point lies within the file's ranges, for a tyre object
        (Magic Formula or theoretical slip) at up to 100 000 points given as columns
        (`fz` N, `kappa`, `alpha_deg`, `gamma_deg`, optional `pressure` Pa overriding the
        object's). `side` (left or right) mirrors a file measured on the other side; by
        default the file's own side, nothing mirrored.
      operationId: post_forces
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ForcesBody'
        required: true
      responses:
        '200':
          description: The forces
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ForcesAnswer'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/tires/{id}:
    get:
      tags:
      - tires
      summary: 'One built-in tyre: its summary, its attribution and its file''s text under `tir`.'
      operationId: get
      parameters:
      - name: id
        in: path
        description: Tyre id, as listed by GET /v1/tires
        required: true
        schema:
          type: string
      responses:
        '200':
          description: The tyre
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TireDetail'
        '400':
          description: '`invalid_path`: a path segment could not be decoded'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`host_not_allowed`: the `Host` header is not allowed (`--allowed-host`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`not_found`: no such route'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/ymd:
    post:
      tags:
      - maps
      summary: |-
        The yaw moment diagram at one speed (model.md section 16): over a grid of vehicle
        slip angle β and road-wheel steer δ, the yaw moment N the car has in longitudinal
        and lateral equilibrium but not in yaw. Lines of constant β (each traced from its
        δ = 0 point, reached from β = 0) and of constant δ (columnar points with
        `beta_deg`, `delta_deg`, `ay`, `ay_g`, `yaw_moment`, `cn` and the section 7
        fields), the trim points (N = 0, the steady states) with ∂N/∂β and ∂N/∂δ, the
        largest ã_y and the largest trimmed ã_y.
      operationId: post_ymd
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/YmdBody'
        required: true
      responses:
        '200':
          description: The yaw moment diagram
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/YmdResponse'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
  /v1/ymd/stream:
    post:
      tags:
      - maps
      summary: |-
        The yaw moment diagram as NDJSON: `{"progress": {"done", "total"}}` lines as
        constant-β lines finish (the last step is the trim points), then one
        `{"result": …}` (the body of `/v1/ymd`) or `{"error": …}`. Input errors and a full
        queue are answered before streaming, as by `/v1/ymd`.
      operationId: post_ymd_stream
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/YmdBody'
        required: true
      responses:
        '200':
          description: NDJSON lines
          content:
            application/x-ndjson:
              schema:
                $ref: '#/components/schemas/StreamLine'
        '400':
          description: '`malformed_json`: the body is not JSON (line and column in the message); `unreadable_body`: the request body could not be read'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: '`unauthorized`: the library needs `Authorization: Bearer <token>` with a live token'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '403':
          description: '`cross_site_request`: a browser request from another site, not allowed by `--cors-origin`; `host_not_allowed`: the `Host` header is not allowed (`--allowed-host`); `library_locked`: the library has no token and the server is not on a loopback address (the message says how to add one)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: '`unknown_preset`: no such preset; the message names the known ones; `setup_not_found`: no saved set-up has this name; `version_not_found`: the set-up has no such version'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '410':
          description: '`setup_gone`: the set-up was deleted (an admin can restore it)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: '`body_too_large`: the body is over the size limit (`GET /v1/limits`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '415':
          description: '`unsupported_media_type`: the `Content-Type` is not one the endpoint accepts'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: '`invalid_input`: wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest); `too_many_solves`: the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '429':
          description: '`too_many_failed_authentications`: too many failed authentications from this address; retry after `Retry-After` seconds'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '500':
          description: '`internal`: a bug of the service'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: '`queue_full`: the compute queue is full; retry after `Retry-After` seconds; `deadline_exceeded`: the computation passed the deadline and was stopped; `cancelled`: the computation was stopped before it finished; `library_unavailable`: the library''s database is not available'
          headers:
            Retry-After:
              schema:
                type: integer
              description: Seconds after which a retry may succeed (queue_full)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
components:
  schemas:
    Aero:
      type: object
      description: Aerodynamic downforce and drag, (7.18).
      properties:
        air_density:
          type: number
          format: double
          description: Air density ρ_a, kg/m³.
          maximum: 1.5
          minimum: 0.5
        drag_area:
          type: number
          format: double
          description: Drag area S_a C_x, m².
          maximum: 10
          minimum: 0
        front_downforce_area:
          type: number
          format: double
          description: Front downforce area S_a C_z1, m².
          maximum: 10
          minimum: 0
        rear_downforce_area:
          type: number
          format: double
          description: Rear downforce area S_a C_z2, m².
          maximum: 10
          minimum: 0
      additionalProperties: false
    AnalyzeBody:
      allOf:
      - type: object
        properties:
          lateral_acceleration:
            type:
            - number
            - 'null'
            format: double
            description: Lateral acceleration a_y, m/s² (Y = m a_y).
            maximum: 100
            minimum: -100
          lateral_force:
            type:
            - number
            - 'null'
            format: double
            description: Lateral force Y at G, N.
            maximum: 1000000
            minimum: -1000000
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          preset:
            type:
            - string
            - 'null'
            description: A preset id.
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
          speeds:
            type:
            - array
            - 'null'
            items:
              type: number
              format: double
              maximum: 540
              minimum: 0
            description: Speeds for the aerodynamic loads, m/s.
            maxItems: 1000
          speeds_kmh:
            type:
            - array
            - 'null'
            items:
              type: number
              format: double
              maximum: 540
              minimum: 0
            description: The same in km/h (merged with `speeds`).
            maxItems: 1000
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      - anyOf:
        - type: object
          title: '`lateral_acceleration`'
          properties:
            lateral_force:
              type: 'null'
        - type: object
          title: '`lateral_force`'
          properties:
            lateral_acceleration:
              type: 'null'
      description: |-
        Body of `POST /v1/setup/analyze`: a car (exactly one of `setup` and `preset`, the
        preset optionally with a `patch`), optional speeds and optionally one of a lateral
        acceleration and a lateral force (at G, split between the axles as the static
        weight is, N_X = 0).
    AngleRange:
      type: object
      description: |-
        An angle grid of the yaw moment diagram, deg: `from`, `from + step`, … up to `to`,
        with −45 ≤ `from` < `to` ≤ 45 (negative and positive values alike).
      required:
      - from
      - to
      - step
      properties:
        from:
          type: number
          format: double
          description: First value, deg.
          minimum: -45
          exclusiveMaximum: 45
        step:
          type: number
          format: double
          description: Spacing, deg.
          maximum: 90
          minimum: 0.045
        to:
          type: number
          format: double
          description: Last value, deg (greater than `from`).
          maximum: 45
          exclusiveMinimum: -45
      additionalProperties: false
    Axle:
      type: object
      description: 'One axle: geometry, roll stiffness, alignment and tyre.'
      required:
      - track
      - roll_center_height
      - roll_stiffness
      - tire
      properties:
        camber_arm:
          oneOf:
          - type: number
            title: negative
            format: double
            exclusiveMaximum: 0
          - type: number
            title: positive
            format: double
            exclusiveMinimum: 0
          - type: 'null'
          description: |-
            Camber arm c_i of (7.15), m, positive inboard; not 0; `None` (null) = infinite
            (wheel stays parallel to the body).
        roll_center_height:
          type: number
          format: double
          description: |-
            Height q_i of the no-roll centre, m; at most this set-up's `cg_height` (a rule
            the schema's maximum, the largest `cg_height`, cannot state).
          maximum: 2
          minimum: -0.3
        roll_steer:
          type: number
          format: double
          description: |-
            Roll steer of both wheels per radian of suspension roll φ_i^s, rad/rad
            (positive steers into the turn).
          maximum: 1
          minimum: -1
        roll_stiffness:
          type: number
          format: double
          description: Suspension roll stiffness k_φi^s (springs and bars), N m/rad.
          maximum: 100000000
          exclusiveMinimum: 0
        static_camber_deg:
          type: number
          format: double
          description: Static camber γ_i^0, deg, negative = top of wheel towards the centreline.
          maximum: 10
          minimum: -10
        static_toe_deg:
          type: number
          format: double
          description: Static toe δ_i^0, deg, positive = toe-in.
          maximum: 5
          minimum: -5
        tire:
          $ref: '#/components/schemas/Tire'
          description: The tyre, tagged by `model` (model.md sections 4 and 12).
        tire_radial_stiffness:
          type:
          - number
          - 'null'
          format: double
          description: Radial stiffness p_i of one tyre, N/m; `None` means rigid tyres.
          maximum: 1000000000
          exclusiveMinimum: 0
        track:
          type: number
          format: double
          description: Track t_i, m.
          maximum: 3
          minimum: 0.5
      additionalProperties: false
    AxleLateralResponse:
      type: object
      description: Roll and load transfer of one axle under the lateral force.
      required:
      - lateral_force
      - roll_suspension
      - roll_suspension_deg
      - roll_tire
      - roll_tire_deg
      - spring_moment
      - load_transfer
      - load_transfer_links
      - load_transfer_springs
      properties:
        lateral_force:
          type: number
          format: double
          description: Axle lateral force Y_i (Y1 = Y a2/l, Y2 = Y a1/l), N.
        load_transfer:
          type: number
          format: double
          description: Lateral load transfer ΔZ_i = ΔZ_i^Y + ΔZ_i^L, N.
        load_transfer_links:
          type: number
          format: double
          description: Part through the links, ΔZ_i^Y = Y_i q_i/t_i, N.
        load_transfer_springs:
          type: number
          format: double
          description: Part through springs and tyres, ΔZ_i^L = M_i/t_i, N.
        roll_suspension:
          type: number
          format: double
          description: Suspension roll φ_i^s = M_i/k_φi^s, rad.
        roll_suspension_deg:
          type: number
          format: double
          description: Suspension roll φ_i^s, deg.
        roll_tire:
          type: number
          format: double
          description: Tyre roll φ_i^p = (Y_i q_i + M_i)/k_φi^p, rad (0 for rigid tyres).
        roll_tire_deg:
          type: number
          format: double
          description: Tyre roll φ_i^p, deg.
        spring_moment:
          type: number
          format: double
          description: Spring moment M_i = k_φi^s φ_i^s on the body, N m.
    AxleLoads:
      type: object
      description: A quantity per axle.
      required:
      - front
      - rear
      properties:
        front:
          type: number
          format: double
          description: Front axle (axle 1), N.
        rear:
          type: number
          format: double
          description: Rear axle (axle 2), N.
    AxleRollStiffnesses:
      type: object
      description: Roll stiffnesses of one axle, N m/rad.
      required:
      - suspension
      - total
      properties:
        suspension:
          type: number
          format: double
          description: Suspension (springs and bars) k_φi^s, N m/rad.
        tire:
          type:
          - number
          - 'null'
          format: double
          description: Tyres k_φi^p = p_i t_i²/2, N m/rad; `null` for rigid tyres (infinite).
        total:
          type: number
          format: double
          description: Suspension and tyres in series, 1/k_φi = 1/k_φi^s + 1/k_φi^p, N m/rad.
    AyLineOut:
      type: object
      description: 'A constant-ã_y line: on each speed''s primary branch, the first point with u r = ay.'
      required:
      - ay
      - points
      properties:
        ay:
          type: number
          format: double
          description: Lateral acceleration level, m/s².
        points:
          $ref: '#/components/schemas/PointColumns'
          description: |-
            On each speed's primary branch the first point with u r = ay, in increasing
            speed (only speeds whose limit reaches the level).
    CacheStatus:
      type: string
      description: |-
        Whether a `/v1/map` or `/v1/compare` answer came from the cache of answers that
        name saved versions (the `X-Gripmap-Cache` header): `hit`, kept from an earlier
        request naming the same versions with the same rest of the body (access and the
        versions' existence are checked all the same; no solve, no encoding); `miss`,
        computed for this request (as is every answer to a body naming no saved version,
        and every answer while the cache is off).
      enum:
      - hit
      - miss
    Change:
      type: object
      description: One differing field.
      required:
      - path
      properties:
        a:
          description: The value in `a`; null when `a` does not have the field.
        b:
          description: The value in `b`; null when `b` does not have the field.
        path:
          type: string
          description: JSON path in the set-up (`rear.roll_stiffness`, `speeds[2]`).
        unit:
          type: string
          description: |-
            The field's unit (from the set-up rules tables; `""` dimensionless), absent for
            fields without one (names, tags, file texts).
    Channels:
      type: object
      description: |-
        The mathematical channels, one column per quantity, one entry per sample; `None`
        where the quantity is undefined at that sample.
      required:
      - t
      - v
      - beta_deg
      - velocity_center_x
      - velocity_center_y
      - speed
      - a_t
      - a_n
      - path_radius
      - r_dot
      - r_dot_estimated
      - accel_center_x
      - accel_center_y
      - a_c_x
      - a_c_y
      - x_n
      - psi_deg
      - x
      - y
      properties:
        a_c_x:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            a_Cx = a_x − ṙ R − r² S, x acceleration of the velocity centre C, m/s²; `None`
            at r = 0.
        a_c_y:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            a_Cy = a_y + ṙ S − r² R, y acceleration of the velocity centre C, m/s²; `None`
            at r = 0.
        a_n:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Centripetal acceleration a_n = (u a_y − v a_x)/V, m/s²; `None` at V = 0.
        a_t:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Tangential acceleration a_t = (u a_x + v a_y)/V, m/s²; `None` at V = 0.
        accel_center_x:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            x_K = (r² a_x − ṙ a_y)/(r⁴ + ṙ²), x of the acceleration centre K, m; `None` at
            r⁴ + ṙ² = 0.
        accel_center_y:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            y_K = (r² a_y + ṙ a_x)/(r⁴ + ṙ²), y of the acceleration centre K, m; `None` at
            r⁴ + ṙ² = 0.
        beta_deg:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: β = v/u expressed in degrees (β · 180/π), deg; `None` at u = 0.
        path_radius:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Radius of curvature of G's path R_G = V²/a_n, m; `None` at a_n = 0.
        psi_deg:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Yaw angle ψ = ∫ r dt from ψ = 0 at the first sample, deg.
        r_dot:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            Yaw acceleration ṙ, rad/s² (given, or estimated; `None` only when estimated from
            a single sample).
        r_dot_estimated:
          type: array
          items:
            type: boolean
          description: Whether `r_dot` was estimated from r(t) rather than given.
        speed:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: V = √(u² + v²), speed of G, m/s.
        t:
          type: array
          items:
            type: number
            format: double
          description: Time t, s (passed through).
        v:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Lateral velocity of G, v = u tan β̂, m/s.
        velocity_center_x:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: S = −v/r, x of the velocity centre C in the vehicle frame, m; `None` at r = 0.
        velocity_center_y:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: R = u/r, y of the velocity centre C in the vehicle frame, m; `None` at r = 0.
        x:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: X of G in the earth frame, ∫ (u cos ψ − v sin ψ) dt from 0, m.
        x_n:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            x_N = J_z ṙ/(m a_y), distance of the lateral force ahead of G, m; `None` at
            a_y = 0 and everywhere unless both mass and yaw inertia are given.
        y:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Y of G in the earth frame, ∫ (u sin ψ + v cos ψ) dt from 0, m.
    CompareBody:
      type: object
      description: |-
        Body of `POST /v1/compare`: 2 to 6 entries on one grid; the first is the
        baseline. Grid members default to the first entry's preset grid.
      required:
      - entries
      properties:
        ay_levels:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
            maximum: 100
            exclusiveMinimum: 0
          description: Levels of the constant-lateral-acceleration lines, m/s².
          maxItems: 1000
        entries:
          type: array
          items:
            $ref: '#/components/schemas/CompareEntry'
          description: The cars compared, the baseline first.
          maxItems: 6
          minItems: 2
        speeds:
          oneOf:
          - $ref: '#/components/schemas/Speeds'
            description: Speeds of the constant-speed lines, m/s.
          - type: 'null'
        steer_deg:
          oneOf:
          - $ref: '#/components/schemas/SteerRange'
            description: Road-wheel steer grid, deg.
          - type: 'null'
        steer_lines_deg:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
            maximum: 45
            minimum: 0
          description: |-
            Road-wheel steer of the constant-steer lines, deg; default every whole degree
            of the steer range.
          maxItems: 1000
        wheels:
          type:
          - boolean
          - 'null'
          description: Include per-wheel data in the line columns; default false.
      additionalProperties: false
    CompareEntry:
      allOf:
      - type: object
        properties:
          label:
            type:
            - string
            - 'null'
            description: Label, 1–60 characters; default `A`, `B`, … by position.
            maxLength: 60
            minLength: 1
          longitudinal_acceleration:
            type:
            - number
            - 'null'
            format: double
            description: Pseudo longitudinal acceleration a_x^p of this entry, m/s²; default 0.
            maximum: 5
            minimum: -5
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          preset:
            type:
            - string
            - 'null'
            description: A preset id.
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      description: |-
        One entry of a comparison: a car and its condition. Give exactly one of `setup`
        and `preset` (the preset optionally with a `patch`).
    CompareResponse:
      type: object
      description: Every entry's MAP and the differences to the baseline.
      required:
      - entries
      - differences
      - stats
      properties:
        differences:
          type: array
          items:
            $ref: '#/components/schemas/Difference'
          description: One per entry after the first.
        entries:
          type: array
          items:
            $ref: '#/components/schemas/EntryOut'
          description: Every entry's MAP, in request order.
        stats:
          $ref: '#/components/schemas/MapStats'
          description: Counts over all entries (the sum of their computation times).
    CountRange:
      type: object
      description: An inclusive range of counts.
      required:
      - min
      - max
      properties:
        max:
          type: integer
          description: Most (count).
          minimum: 0
        min:
          type: integer
          description: Fewest (count).
          minimum: 0
    CurvesBody:
      allOf:
      - type: object
        required:
        - tire
        properties:
          fz:
            type:
            - array
            - 'null'
            items:
              type: number
              format: double
              maximum: 1000000
              exclusiveMinimum: 0
            description: |-
              Loads of the curves, N (at most 20); default 0.5, 1 and 1.5 × FNOMIN (or
              `nominal_load`).
            maxItems: 20
            minItems: 1
          pressure:
            type:
            - number
            - 'null'
            format: double
            description: Inflation pressure, Pa, overriding the tyre object's (Magic Formula tyres only).
          tire:
            $ref: '#/components/schemas/Tire'
            description: A tyre object, as on an axle.
        additionalProperties: false
      - oneOf:
        - type: object
          title: a theoretical_slip tyre
          properties:
            pressure:
              type: 'null'
            tire:
              $ref: '#/components/schemas/TireParams'
        - type: object
          title: a magic_formula tyre
          properties:
            tire:
              $ref: '#/components/schemas/MagicFormulaTire'
      description: Body of `POST /v1/tires/curves`.
    DiffBody:
      type: object
      description: |-
        Body of `POST /v1/setups/diff`: two set-ups, each a saved version's address
        (`"name@3"`, or `"name"` for its latest) or a set-up object.
      required:
      - a
      - b
      properties:
        a:
          oneOf:
          - type: string
            description: 'A saved version: `name@3`, or `name` for the latest'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          - $ref: '#/components/schemas/SetUp'
        b:
          oneOf:
          - type: string
            description: 'A saved version: `name@3`, or `name` for the latest'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          - $ref: '#/components/schemas/SetUp'
      additionalProperties: false
    Difference:
      type: object
      description: Per-speed differences of one entry to the baseline; null where a line has no value.
      required:
      - label
      - baseline
      - u
      - limit_ay
      - limit_ay_diff
      - curvature_gain
      - curvature_gain_diff
      - stability_loss_delta_deg
      - stability_loss_delta_deg_diff
      - stability_loss_ay
      - stability_loss_ay_diff
      - understeer_gradient
      - understeer_gradient_diff
      properties:
        baseline:
          type: string
          description: The baseline's label.
        curvature_gain:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Its curvature gain ρ/δ at the grid's first non-zero δ, 1/(m rad).
        curvature_gain_diff:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Its curvature gain minus the baseline's, 1/(m rad).
        label:
          type: string
          description: This entry's label.
        limit_ay:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: This entry's limit ã_y per speed, m/s².
        limit_ay_diff:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Its limit ã_y minus the baseline's, m/s².
        stability_loss_ay:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: The lateral acceleration ã_y where each speed line stops being stable, m/s².
        stability_loss_ay_diff:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Its stability-loss ã_y minus the baseline's, m/s².
        stability_loss_delta_deg:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            The steer where each speed line stops being stable (its `stability_loss`),
            deg; null where the whole line is stable.
        stability_loss_delta_deg_diff:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Its stability-loss steer minus the baseline's, deg.
        u:
          type: array
          items:
            type: number
            format: double
          description: Speeds, m/s.
        understeer_gradient:
          type: array
          items:
            type: array
            items:
              type:
              - number
              - 'null'
              format: double
          description: |-
            The understeer gradient `handling_ay` (rad per m/s²; positive understeers) at
            each of the grid's ã_y levels (outer, in the order of `ay_levels`) and speed
            (inner), read off the solved constant-ã_y points; null where the speed's line
            does not reach the level.
        understeer_gradient_diff:
          type: array
          items:
            type: array
            items:
              type:
              - number
              - 'null'
              format: double
          description: Its understeer gradient minus the baseline's, as `understeer_gradient`.
    Differential:
      oneOf:
      - type: object
        description: Equal torques on both wheels.
        required:
        - type
        properties:
          type:
            type: string
            enum:
            - open
        additionalProperties: false
      - type: object
        description: Equal wheel speeds.
        required:
        - type
        properties:
          type:
            type: string
            enum:
            - locked
        additionalProperties: false
      - type: object
        description: Torque bias (7.25)–(7.26).
        required:
        - efficiency
        - type
        properties:
          efficiency:
            type: number
            format: double
            description: Internal efficiency η_h, 0 < η_h ≤ 1 (torque bias ratio 1/η_h), dimensionless.
            maximum: 1
            exclusiveMinimum: 0
          sharpness:
            type: number
            format: double
            description: |-
              Sharpness χ of the lock transition, s (at most 1e6 s, a bound model.md does
              not state: a thousand times the default).
            maximum: 1000000
            exclusiveMinimum: 0
          type:
            type: string
            enum:
            - limited_slip
        additionalProperties: false
      description: The differential, tagged by `type`.
    Driveline:
      type: object
      description: The driven rear axle.
      required:
      - rolling_radius
      - differential
      properties:
        differential:
          $ref: '#/components/schemas/Differential'
          description: Differential law (model.md section 6).
        rolling_radius:
          type: number
          format: double
          description: Rolling radius r_2 of the driven wheels, m.
          maximum: 1
          minimum: 0.1
      additionalProperties: false
    Ellipse:
      type: object
      description: |-
        The combined-slip envelope at one load: the forces along the ellipse in slip space
        whose semi-axes are the slips of the pure-slip peaks (κ of peak F_x, α of peak
        |F_y| at this load), a closed loop.
      required:
      - fz
      - fx
      - fy
      properties:
        fx:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Longitudinal force, N (null where the model's force is not finite).
        fy:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Lateral force, N (null where the model's force is not finite).
        fz:
          type: number
          format: double
          description: Vertical load, N.
    EntryOut:
      type: object
      description: One entry's MAP.
      required:
      - label
      - longitudinal_acceleration
      - map
      properties:
        label:
          type: string
          description: The entry's label.
        longitudinal_acceleration:
          type: number
          format: double
          description: Its pseudo longitudinal acceleration, m/s².
        map:
          $ref: '#/components/schemas/MapResponse'
          description: Its MAP (the body of `/v1/map`).
    ErrorBody:
      type: object
      description: 'The JSON body of an error: `{"error": {...}}`.'
      required:
      - error
      properties:
        error:
          $ref: '#/components/schemas/ErrorDetail'
          description: The error.
    ErrorCode:
      type: string
      description: |
        Stable error code; each has one HTTP status:
        - `malformed_json` (400): the body is not JSON (line and column in the message)
        - `malformed_csv` (400): the CSV upload is not UTF-8 or not CSV
        - `unreadable_body` (400): the request body could not be read
        - `invalid_path` (400): a path segment could not be decoded
        - `cross_site_request` (403): a browser request from another site, not allowed by `--cors-origin`
        - `host_not_allowed` (403): the `Host` header is not allowed (`--allowed-host`)
        - `unknown_preset` (404): no such preset; the message names the known ones
        - `not_found` (404): no such route
        - `method_not_allowed` (405): the route exists, the method does not
        - `body_too_large` (413): the body is over the size limit (`GET /v1/limits`)
        - `unsupported_media_type` (415): the `Content-Type` is not one the endpoint accepts
        - `invalid_input` (422): wrong types, unknown or missing members, values out of range: every failing field by JSON path (at most 20; `more_fields` counts the rest)
        - `too_many_solves` (422): the grid asks for more solves than allowed (`GET /v1/limits`), counted before computing
        - `output_too_large` (422): the answer would have more values than allowed
        - `beyond_limit` (422): `/v1/solve` (or the starting point of `/v1/simulate`, `/v1/frequency-response`) past the line's limit (the limit in the message)
        - `no_solution` (422): no steady state on the primary branch (`/v1/solve`, the starting point of `/v1/simulate` or `/v1/frequency-response`), or a simulation could not continue
        - `internal` (500): a bug of the service
        - `queue_full` (503): the compute queue is full; retry after `Retry-After` seconds
        - `deadline_exceeded` (503): the computation passed the deadline and was stopped
        - `cancelled` (503): the computation was stopped before it finished
        - `malformed_if_match` (400): `If-Match` is not one strong ETag of a version
        - `unauthorized` (401): the library needs `Authorization: Bearer <token>` with a live token
        - `insufficient_role` (403): the token's role is too low for this request
        - `library_locked` (403): the library has no token and the server is not on a loopback address (the message says how to add one)
        - `setup_not_found` (404): no saved set-up has this name
        - `version_not_found` (404): the set-up has no such version
        - `setup_deleted` (409): the set-up was deleted: restore it before saving a version
        - `setup_not_deleted` (409): the set-up is not deleted
        - `setup_gone` (410): the set-up was deleted (an admin can restore it)
        - `precondition_failed` (412): `If-Match` is not the latest version's ETag (the `ETag` header is the latest's)
        - `precondition_required` (428): the set-up exists: saving a version needs `If-Match`
        - `too_many_failed_authentications` (429): too many failed authentications from this address; retry after `Retry-After` seconds
        - `library_unavailable` (503): the library's database is not available
      enum:
      - malformed_json
      - malformed_csv
      - unreadable_body
      - invalid_path
      - cross_site_request
      - host_not_allowed
      - unknown_preset
      - not_found
      - method_not_allowed
      - body_too_large
      - unsupported_media_type
      - invalid_input
      - too_many_solves
      - output_too_large
      - beyond_limit
      - no_solution
      - internal
      - queue_full
      - deadline_exceeded
      - cancelled
      - malformed_if_match
      - unauthorized
      - insufficient_role
      - library_locked
      - setup_not_found
      - version_not_found
      - setup_deleted
      - setup_not_deleted
      - setup_gone
      - precondition_failed
      - precondition_required
      - too_many_failed_authentications
      - library_unavailable
    ErrorDetail:
      type: object
      description: What went wrong.
      required:
      - code
      - message
      - fields
      properties:
        code:
          $ref: '#/components/schemas/ErrorCode'
          description: Stable code (its HTTP status is fixed, see [`ErrorCode`]).
        fields:
          type: array
          items:
            $ref: '#/components/schemas/FieldError'
          description: The offending fields, as JSON paths relative to the request body; at most 20.
        message:
          type: string
          description: In words.
        more_fields:
          type: integer
          description: How many more fields failed than are listed (count); present only when > 0.
          minimum: 0
    FieldError:
      type: object
      description: |-
        One violated rule: where, what is wrong and, for a number out of its range, the
        range and the value received.
      required:
      - path
      - message
      properties:
        got:
          type:
          - number
          - 'null'
          format: double
          description: 'Range errors: the number received, in `unit` (null when it was not finite).'
        max:
          type: number
          format: double
          description: 'Range errors: the upper bound, in `unit`; absent when unbounded above.'
        max_exclusive:
          type: boolean
          description: 'Range errors: whether `max` itself is excluded.'
        message:
          type: string
          description: |-
            What the value must be, with the value received, e.g.
            `must be between 50 and 5000 kg (got 20)`.
        min:
          type: number
          format: double
          description: 'Range errors: the lower bound, in `unit`; absent when unbounded below.'
        min_exclusive:
          type: boolean
          description: 'Range errors: whether `min` itself is excluded.'
        path:
          type: string
          description: |-
            JSON path of the offending value, dot-separated with `[k]` for array elements
            (`setup.front.tire.friction`, `speeds[3]`); empty for the body itself.
        unit:
          type: string
          description: |-
            Range errors: the unit of `min`, `max` and `got` (`kg`, `m/s²`, `deg`,
            `N m/rad`), `""` when dimensionless.
    FieldSensitivity:
      type: object
      description: |-
        The sensitivities of the limit to one set-up field, one value per speed (null
        where the limit's kind is `none`).
      required:
      - path
      - value
      - unit
      - d_limit_ay
      - elasticity
      - one_percent
      properties:
        d_limit_ay:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: d(limit ã_y)/dp, m/s² per unit of the field (per rad for `_deg` fields).
        elasticity:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            (p/ã*)(dã*/dp), dimensionless: the limit's relative change per relative change
            of the field (null also where ã* = 0).
        one_percent:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            The linear estimate of the change of the limit for a +1 % change of the field,
            m/s² (derivative × 1 % of the value).
        path:
          type: string
          description: The field's JSON path in the set-up, as `rear.roll_stiffness`.
        unit:
          type: string
          description: |-
            The field's unit (`deg` for angles, whose derivatives are per radian; empty
            when dimensionless).
        value:
          type: number
          format: double
          description: Its value in the set-up, in `unit`.
    ForceColumns:
      type: object
      description: 'The forces at each point: columns.'
      required:
      - fx
      - fy
      - inside_range
      properties:
        fx:
          type: array
          items:
            type: number
            format: double
          description: Longitudinal forces F_x, N.
        fy:
          type: array
          items:
            type: number
            format: double
          description: Lateral forces F_y, N.
        inside_range:
          type: array
          items:
            type: boolean
          description: |-
            Whether each point lies within the file's FZ, κ, α and γ ranges (in the file's
            frame); always true for a theoretical_slip tyre.
    ForcePoints:
      type: object
      description: 'The points of `/v1/tires/forces`: columns of equal length.'
      required:
      - fz
      - kappa
      - alpha_deg
      - gamma_deg
      properties:
        alpha_deg:
          type: array
          items:
            type: number
            format: double
            maximum: 89
            minimum: -89
          description: Slip angles α, deg.
          maxItems: 100000
        fz:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000
            exclusiveMinimum: 0
          description: Vertical loads F_z, N (each > 0).
          maxItems: 100000
        gamma_deg:
          type: array
          items:
            type: number
            format: double
            maximum: 89
            minimum: -89
          description: Inclinations γ, deg (ISO-W, model.md section 1's sign).
          maxItems: 100000
        kappa:
          type: array
          items:
            type: number
            format: double
            maximum: 10
            minimum: -1
          description: Practical longitudinal slips κ (dimensionless).
          maxItems: 100000
        pressure:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: |-
            Inflation pressures, Pa, overriding the tyre object's (Magic Formula tyres
            only; each within the file's range).
      additionalProperties: false
    ForcesAnswer:
      type: object
      description: The answer of `POST /v1/tires/forces`.
      required:
      - points
      properties:
        points:
          $ref: '#/components/schemas/ForceColumns'
          description: One entry per point.
    ForcesBody:
      allOf:
      - type: object
        required:
        - tire
        - points
        properties:
          points:
            $ref: '#/components/schemas/ForcePoints'
            description: The points, at most 100 000.
          side:
            oneOf:
            - $ref: '#/components/schemas/Side'
              description: The wheel's side; default the file's own (nothing mirrored).
            - type: 'null'
          tire:
            $ref: '#/components/schemas/Tire'
            description: A tyre object, as on an axle.
        additionalProperties: false
      - oneOf:
        - type: object
          title: a theoretical_slip tyre
          properties:
            points:
              type: object
              properties:
                pressure:
                  type: 'null'
            tire:
              $ref: '#/components/schemas/TireParams'
        - type: object
          title: a magic_formula tyre
          properties:
            tire:
              $ref: '#/components/schemas/MagicFormulaTire'
      description: Body of `POST /v1/tires/forces`.
    FrequencyRange:
      type: object
      description: '`points` frequencies from `from` to `to`, evenly spaced in log f.'
      required:
      - from
      - to
      - points
      properties:
        from:
          type: number
          format: double
          description: Lowest frequency, Hz.
          maximum: 1000
          exclusiveMinimum: 0
        points:
          type: integer
          format: int32
          description: Number of frequencies (1 to 10000; 1 gives `from` only).
          maximum: 10000
          minimum: 1
        to:
          type: number
          format: double
          description: Highest frequency, Hz (at least `from`).
          maximum: 1000
          exclusiveMinimum: 0
      additionalProperties: false
    FrequencyResponse:
      type: object
      description: The frequency response at one operating point.
      required:
      - u
      - delta_deg
      - linearisation
      - frequency_hz
      - yaw_rate
      - ay
      - beta
      properties:
        ay:
          $ref: '#/components/schemas/Response'
          description: Lateral acceleration v̇ + u r per rad of δ_v, m/s² per rad.
        beta:
          $ref: '#/components/schemas/Response'
          description: β = v/u per rad of δ_v, rad/rad.
        delta_deg:
          type: number
          format: double
          description: Road-wheel steer of the operating point, deg.
        frequency_hz:
          type: array
          items:
            type: number
            format: double
          description: Frequencies, Hz.
        linearisation:
          $ref: '#/components/schemas/Linearisation'
          description: The linearisation used.
        u:
          type: number
          format: double
          description: Forward speed of the operating point, m/s.
        yaw_rate:
          $ref: '#/components/schemas/Response'
          description: Yaw rate r per rad of δ_v, 1/s (the same number as (deg/s)/deg).
    FrequencyResponseBody:
      allOf:
      - type: object
        required:
        - u
        - frequencies_hz
        properties:
          delta_deg:
            type:
            - number
            - 'null'
            format: double
            description: Road-wheel steer of the operating point, deg; default 0.
            maximum: 45
            minimum: -45
          frequencies_hz:
            $ref: '#/components/schemas/FrequencyRange'
            description: The frequencies (required).
          linearisation:
            oneOf:
            - $ref: '#/components/schemas/Linearisation'
              description: |-
                `housing_speed` (default: states u, v, r, the differential housing speed held)
                or `constant_speed` (states v, r).
            - type: 'null'
          longitudinal_acceleration:
            type:
            - number
            - 'null'
            format: double
            description: Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
            maximum: 5
            minimum: -5
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          preset:
            type:
            - string
            - 'null'
            description: A preset id.
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
          u:
            type: number
            format: double
            description: Forward speed of the operating point, m/s (required).
            maximum: 150
            exclusiveMinimum: 0
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      description: |-
        Body of `POST /v1/frequency-response`: a car, the operating point (a steady state
        at `u` and `delta_deg`, default straight running), log-spaced frequencies and the
        linearisation.
    FrequencyResponseWithProvenance:
      allOf:
      - $ref: '#/components/schemas/FrequencyResponse'
      - type: object
        properties:
          provenance:
            $ref: '#/components/schemas/SavedProvenance'
      description: FrequencyResponse, with the saved version it was computed from
    FxKappa:
      type: object
      description: F_x against κ at one load.
      required:
      - fz
      - kappa
      - fx
      properties:
        fx:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Longitudinal force, N (null where the model's force is not finite).
        fz:
          type: number
          format: double
          description: Vertical load, N.
        kappa:
          type: array
          items:
            type: number
            format: double
          description: Practical longitudinal slip κ (dimensionless).
    FyAlpha:
      type: object
      description: F_y against α at one load.
      required:
      - fz
      - alpha_deg
      - fy
      properties:
        alpha_deg:
          type: array
          items:
            type: number
            format: double
          description: Slip angle α, deg.
        fy:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Lateral force, N (null where the model's force is not finite).
        fz:
          type: number
          format: double
          description: Vertical load, N.
    Grid:
      type: object
      description: The requested grid of one MAP.
      required:
      - speeds
      - steer_deg
      - steer_lines_deg
      - ay_levels
      properties:
        ay_levels:
          type: array
          items:
            type: number
            format: double
          description: Levels ã_y of the constant-lateral-acceleration lines, m/s².
        speeds:
          type: array
          items:
            type: number
            format: double
          description: Forward speeds u of the constant-speed lines, m/s, increasing.
        steer_deg:
          $ref: '#/components/schemas/StepRange'
          description: Road-wheel steer grid δ of the constant-speed lines, deg.
        steer_lines_deg:
          type: array
          items:
            type: number
            format: double
          description: Road-wheel steer δ of the constant-steer lines, deg.
    GridMaximum:
      type: object
      description: The grid point of largest |ã_y| (the left turn's when both turns reach it to 1e-9).
      required:
      - ay
      - ay_g
      - beta_deg
      - delta_deg
      - yaw_moment
      properties:
        ay:
          type: number
          format: double
          description: ã_y, m/s².
        ay_g:
          type: number
          format: double
          description: ã_y/g (dimensionless).
        beta_deg:
          type: number
          format: double
          description: Vehicle slip angle, deg.
        delta_deg:
          type: number
          format: double
          description: Road-wheel steer, deg.
        yaw_moment:
          type: number
          format: double
          description: Yaw moment N there, N m.
    HandlingSurface:
      type: object
      description: A triangle mesh, in the layout of Plotly's `mesh3d`.
      required:
      - x
      - y
      - z
      - i
      - j
      - k
      properties:
        i:
          type: array
          items:
            type: integer
            format: int32
            minimum: 0
          description: First vertex of each triangle.
        j:
          type: array
          items:
            type: integer
            format: int32
            minimum: 0
          description: Second vertex of each triangle.
        k:
          type: array
          items:
            type: integer
            format: int32
            minimum: 0
          description: Third vertex of each triangle.
        x:
          type: array
          items:
            type: number
            format: double
          description: ã_y of each vertex, m/s².
        y:
          type: array
          items:
            type: number
            format: double
          description: lρ of each vertex (dimensionless).
        z:
          type: array
          items:
            type: number
            format: double
          description: handling_deg = degrees(δ − lρ) of each vertex, deg.
    Health:
      type: object
      description: '`GET /healthz`.'
      required:
      - status
      - version
      - in_flight
      - queued
      - cancelled_total
      properties:
        cancelled_total:
          type: integer
          format: int64
          description: Jobs stopped because their client went away or their deadline passed.
          minimum: 0
        in_flight:
          type: integer
          description: Compute jobs running now.
          minimum: 0
        queued:
          type: integer
          description: Compute jobs waiting for a slot now.
          minimum: 0
        status:
          type: string
          description: Always `ok`.
        version:
          type: string
          description: The gripmap version.
    InitialState:
      type: object
      description: |-
        The initial steady state: at forward speed `u` and road-wheel steer `delta_deg`
        (default 0: straight running).
      required:
      - u
      properties:
        delta_deg:
          type:
          - number
          - 'null'
          format: double
          description: Road-wheel steer δ_0, deg; default 0.
          maximum: 45
          minimum: -45
        u:
          type: number
          format: double
          description: Forward speed u_0, m/s.
          maximum: 150
          exclusiveMinimum: 0
      additionalProperties: false
    KinematicsBody:
      type: object
      description: |-
        Body of a JSON `POST /v1/kinematics`: equal-length columns in time order, and
        options.
      required:
      - t
      - u
      - beta_hat_deg
      - r
      - ax
      - ay
      properties:
        ax:
          type: array
          items:
            type: number
            format: double
          description: Longitudinal acceleration a_x of G (vehicle frame), m/s².
          maxItems: 1000000
          minItems: 1
        ay:
          type: array
          items:
            type: number
            format: double
          description: Lateral acceleration a_y of G (vehicle frame), m/s².
          maxItems: 1000000
          minItems: 1
        beta_hat_deg:
          type: array
          items:
            type: number
            format: double
          description: Measured vehicle slip angle β̂, deg, within (−90, 90).
          maxItems: 1000000
          minItems: 1
        delta_deg:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: Front wheel steer, deg (optional).
          maxItems: 1000000
          minItems: 1
        mass:
          type:
          - number
          - 'null'
          format: double
          description: Mass m, kg, for x_N.
          maximum: 5000
          exclusiveMinimum: 0
        r:
          type: array
          items:
            type: number
            format: double
          description: Yaw rate r, rad/s.
          maxItems: 1000000
          minItems: 1
        r_dot:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: Yaw acceleration ṙ, rad/s² (optional; estimated when absent).
          maxItems: 1000000
          minItems: 1
        r_dot_window_s:
          type:
          - number
          - 'null'
          format: double
          description: Window of the ṙ estimate, s (default 0.1).
          maximum: 10
          exclusiveMinimum: 0
        t:
          type: array
          items:
            type: number
            format: double
          description: Time t, s, strictly increasing.
          maxItems: 1000000
          minItems: 1
        u:
          type: array
          items:
            type: number
            format: double
          description: Forward speed u of G, m/s.
          maxItems: 1000000
          minItems: 1
        yaw_inertia:
          type:
          - number
          - 'null'
          format: double
          description: Yaw inertia J_z, kg m², for x_N.
          maximum: 100000
          exclusiveMinimum: 0
      additionalProperties: false
    LateralResponse:
      type: object
      description: Roll and load transfer under a lateral force Y at G (N_X = 0).
      required:
      - lateral_force
      - ay
      - roll
      - roll_deg
      - front
      - rear
      properties:
        ay:
          type: number
          format: double
          description: Lateral acceleration a_y = Y/m, m/s².
        front:
          $ref: '#/components/schemas/AxleLateralResponse'
          description: Front axle.
        front_load_transfer_share:
          type:
          - number
          - 'null'
          format: double
          description: |-
            Front share of the load transfer ΔZ_1/(ΔZ_1 + ΔZ_2), dimensionless; `null`
            when the sum is 0 (no lateral force).
        lateral_force:
          type: number
          format: double
          description: Lateral force Y at G, N.
        rear:
          $ref: '#/components/schemas/AxleLateralResponse'
          description: Rear axle.
        roll:
          type: number
          format: double
          description: Body roll angle φ = φ_i^s + φ_i^p (the same for both axles), rad.
        roll_deg:
          type: number
          format: double
          description: Body roll angle φ, deg.
    LimitKind:
      type: string
      description: What a line's limit is (model.md section 15's kinds).
      enum:
      - maximum
      - fold
      - range
      - none
    Limits:
      type: object
      description: |-
        The limits of this server's configuration, for clients that check a request before
        sending it.
      required:
      - max_solves
      - max_body_bytes
      - max_upload_bytes
      - compare_entries
      properties:
        compare_entries:
          $ref: '#/components/schemas/CountRange'
          description: How many entries a comparison holds (count).
        max_body_bytes:
          type: integer
          description: Largest JSON request body, bytes; above it 413 `body_too_large`.
          minimum: 0
        max_solves:
          type: integer
          format: int64
          description: |-
            Most steady-state solves one MAP or comparison may ask for (count); above it
            422 `too_many_solves`.
          minimum: 0
        max_upload_bytes:
          type: integer
          description: Largest `/v1/kinematics` upload, bytes; above it 413 `body_too_large`.
          minimum: 0
    Linearisation:
      type: string
      description: Which linearisation of section 13.
      enum:
      - housing_speed
      - constant_speed
    Lines:
      type: object
      description: The lines of a MAP.
      required:
      - constant_speed
      - constant_steer
      - constant_ay
      properties:
        constant_ay:
          type: array
          items:
            $ref: '#/components/schemas/AyLineOut'
          description: One line per requested ã_y level.
        constant_speed:
          type: array
          items:
            $ref: '#/components/schemas/SpeedLineOut'
          description: One line per requested speed, in increasing speed.
        constant_steer:
          type: array
          items:
            $ref: '#/components/schemas/SteerLineOut'
          description: One line per requested steer line.
    LoadTransferCoefficients:
      type: object
      description: |-
        The coefficients ξ_ij of ΔZ_i = ξ_i1 Y1 + ξ_i2 Y2 (N of load transfer per N of axle
        lateral force, dimensionless); the wheel at y = −t_i/2 gains ΔZ_i.
      required:
      - xi_11
      - xi_12
      - xi_21
      - xi_22
      properties:
        xi_11:
          type: number
          format: double
          description: 'ξ_11: front load transfer per N of front lateral force, dimensionless.'
        xi_12:
          type: number
          format: double
          description: 'ξ_12: front load transfer per N of rear lateral force, dimensionless.'
        xi_21:
          type: number
          format: double
          description: 'ξ_21: rear load transfer per N of front lateral force, dimensionless.'
        xi_22:
          type: number
          format: double
          description: 'ξ_22: rear load transfer per N of rear lateral force, dimensionless.'
    MagicFormulaTag:
      type: string
      description: The `model` tag of a Magic Formula tyre.
      enum:
      - magic_formula
    MagicFormulaTire:
      allOf:
      - type: object
        required:
        - model
        properties:
          alpha_star:
            type: boolean
            description: 'MFeval''s α* mode: α* = tan α and γ* = sin γ (else α* = α, γ* = γ).'
          model:
            $ref: '#/components/schemas/MagicFormulaTag'
            description: '`magic_formula`.'
          pressure:
            type:
            - number
            - 'null'
            format: double
            description: |-
              Inflation pressure, Pa; default the file's INFLPRES. Range: the file's
              PRESMIN–PRESMAX when it has them, else 0.3–3 × NOMPRES.
            exclusiveMinimum: 0
          scaling:
            type: object
            description: |-
              λ overrides (dimensionless, each > 0 and ≤ 10) replacing the file's values;
              keys among the `[SCALING_COEFFICIENTS]` names (`LMUX`, `LMUY`, `LKX`, `LKY`, …).
            additionalProperties:
              type: number
              format: double
              maximum: 10
              exclusiveMinimum: 0
            propertyNames:
              type: string
              pattern: ^(?:[Ll][Ff][Zz][Oo]|[Ll][Cc][Xx]|[Ll][Mm][Uu][Xx]|[Ll][Ee][Xx]|[Ll][Kk][Xx]|[Ll][Hh][Xx]|[Ll][Vv][Xx]|[Ll][Cc][Yy]|[Ll][Mm][Uu][Yy]|[Ll][Ee][Yy]|[Ll][Kk][Yy]|[Ll][Kk][Yy][Cc]|[Ll][Kk][Zz][Cc]|[Ll][Hh][Yy]|[Ll][Vv][Yy]|[Ll][Tt][Rr]|[Ll][Rr][Ee][Ss]|[Ll][Xx][Aa][Ll]|[Ll][Yy][Kk][Aa]|[Ll][Vv][Yy][Kk][Aa]|[Ll][Ss]|[Ll][Mm][Xx]|[Ll][Vv][Mm][Xx]|[Ll][Mm][Yy]|[Ll][Mm][Pp])$
          tir:
            type:
            - string
            - 'null'
            description: The text of a `.tir` file (MSC ADAMS tyre property file, FITTYP 61 or 62).
          tir_id:
            type:
            - string
            - 'null'
            description: The id of a built-in tyre (`GET /v1/tires` lists them).
          tir_sha256:
            type:
            - string
            - 'null'
            description: |-
              SHA-256 of the file's text (hex). Answers fill it in; a request that gives it
              is refused unless the file has that hash (so a recorded set-up cannot silently
              run a changed built-in tyre).
        additionalProperties: false
      - oneOf:
        - type: object
          title: a posted file
          required:
          - tir
          properties:
            tir:
              type: string
            tir_id:
              type: 'null'
        - type: object
          title: built-in `mf61_sample`
          required:
          - tir_id
          properties:
            pressure:
              oneOf:
              - type: number
                format: double
                maximum: 400000
                minimum: 200000
              - type: 'null'
            tir:
              type: 'null'
            tir_id:
              type: string
              enum:
              - mf61_sample
            tir_sha256:
              type:
              - string
              - 'null'
              pattern: ^[Aa]7[Dd]1[Dd][Bb][Bb][Bb]0[Aa]660[Ff]8[Aa]81[Cc][Ee]69[Aa]492740[Aa][Ee][Cc]5[Ff]25[Dd]1[Dd]5[Ff][Aa]7390[Cc][Aa]9[Aa][Cc]13[Cc]3[Aa][Ee]5[Bb]53[Bb][Ee][Ee]$
        - type: object
          title: built-in `mf62_sample`
          required:
          - tir_id
          properties:
            pressure:
              oneOf:
              - type: number
                format: double
                maximum: 400000
                minimum: 200000
              - type: 'null'
            tir:
              type: 'null'
            tir_id:
              type: string
              enum:
              - mf62_sample
            tir_sha256:
              type:
              - string
              - 'null'
              pattern: ^57[Ee][Bb]8[Ff]4[Dd]577895542[Ff][Dd]6[Ee]968[Bb]6253[Dd]87[Ff]44[Bb]75[Dd][Bb]26[Aa]0[Ff]3[Dd][Ee][Ff][Cc]770[Bb][Cc][Ee][Dd][Ff]0427[Bb]9$
        - type: object
          title: built-in `race_slick`
          required:
          - tir_id
          properties:
            pressure:
              oneOf:
              - type: number
                format: double
                maximum: 200000
                minimum: 100000
              - type: 'null'
            tir:
              type: 'null'
            tir_id:
              type: string
              enum:
              - race_slick
            tir_sha256:
              type:
              - string
              - 'null'
              pattern: ^[Ee]699[Ee]182[Aa]635482[Dd]7[Ff][Ee]425[Ff][Dd][Bb][Bb]71116[Aa][Ff][Bb]47[Cc]956[Dd][Ee]4071524[Ff]27[Aa][Cc]7[Aa]04[Ff]674[Aa][Cc]$
        - type: object
          title: built-in `fsae_slick`
          required:
          - tir_id
          properties:
            pressure:
              oneOf:
              - type: number
                format: double
                maximum: 140000
                minimum: 55000
              - type: 'null'
            tir:
              type: 'null'
            tir_id:
              type: string
              enum:
              - fsae_slick
            tir_sha256:
              type:
              - string
              - 'null'
              pattern: ^25[Ff]01[Dd]81[Bb][Ff][Aa]948[Dd]43082[Bb][Cc][Cc]8[Cc][Ee][Aa][Ee]77[Ff][Cc]4[Aa][Aa][Aa]004[Aa]075[Ff][Cc]0[Cc][Bb][Cc]52481[Ff]19[Ee][Dd]6[Bb][Bb]59$
      description: |-
        A Magic Formula 6.1 / 6.2 tyre object as posted (model.md section 12): exactly one
        of `tir` and `tir_id`, and options.
    Manoeuvre:
      oneOf:
      - type: object
        description: δ from the initial δ to `to_deg` linearly over `ramp_s`, then held.
        required:
        - to_deg
        - ramp_s
        - type
        properties:
          ramp_s:
            type: number
            format: double
            description: Duration of the ramp, s.
            maximum: 3600
            minimum: 0.01
          to_deg:
            type: number
            format: double
            description: Final road-wheel steer, deg.
            maximum: 45
            minimum: -45
          type:
            type: string
            enum:
            - ramp_steer
        additionalProperties: false
      - type: object
        description: |-
          δ raised by `delta_deg` (added to the initial δ) linearly from `at_s` over
          `rise_s`, then held.
        required:
        - delta_deg
        - at_s
        - rise_s
        - type
        properties:
          at_s:
            type: number
            format: double
            description: Start of the rise, s.
            maximum: 3600
            minimum: 0
          delta_deg:
            type: number
            format: double
            description: The step, deg (added to the initial δ).
            maximum: 45
            minimum: -45
          rise_s:
            type: number
            format: double
            description: Duration of the rise, s (at least 0.01).
            maximum: 3600
            minimum: 0.01
          type:
            type: string
            enum:
            - step_steer
        additionalProperties: false
      - type: object
        description: δ = δ_0 + A sin(2π f t) for `cycles` periods, then δ_0.
        required:
        - amplitude_deg
        - frequency_hz
        - cycles
        - type
        properties:
          amplitude_deg:
            type: number
            format: double
            description: Amplitude A, deg.
            maximum: 45
            minimum: 0
          cycles:
            type: number
            format: double
            description: Number of periods.
            maximum: 100000
            exclusiveMinimum: 0
          frequency_hz:
            type: number
            format: double
            description: Frequency f, Hz.
            maximum: 1000
            exclusiveMinimum: 0
          type:
            type: string
            enum:
            - sine_steer
        additionalProperties: false
      - type: object
        description: |-
          Piecewise linear δ (absolute, starting at the initial δ) and optionally ω_h
          over strictly increasing times from 0; the last values are held after the
          last time.
        required:
        - t
        - delta_deg
        - type
        properties:
          delta_deg:
            type: array
            items:
              type: number
              format: double
              maximum: 45
              minimum: -45
            description: Road-wheel steer at each time, deg (the first equal to the initial δ).
            maxItems: 100000
            minItems: 2
          omega_h:
            type:
            - array
            - 'null'
            items:
              type: number
              format: double
              maximum: 10000
              exclusiveMinimum: 0
            description: |-
              Housing speed at each time, rad/s (absent: held at the initial
              steady state's).
            maxItems: 100000
            minItems: 2
          t:
            type: array
            items:
              type: number
              format: double
              maximum: 3600
              minimum: 0
            description: Times, s (strictly increasing, the first 0).
            maxItems: 100000
            minItems: 2
          type:
            type: string
            enum:
            - table
        additionalProperties: false
      description: |-
        A manoeuvre: steer angles are road-wheel δ in degrees; ω_h is held at the initial
        steady state's unless a `table` gives it.
    MapBody:
      allOf:
      - type: object
        properties:
          ay_levels:
            type:
            - array
            - 'null'
            items:
              type: number
              format: double
              maximum: 100
              exclusiveMinimum: 0
            description: Levels of the constant-lateral-acceleration lines, m/s².
            maxItems: 1000
          longitudinal_acceleration:
            type:
            - number
            - 'null'
            format: double
            description: |-
              Pseudo longitudinal acceleration a_x^p, m/s² (+0.5 power-on, −0.5 power-off);
              default 0.
            maximum: 5
            minimum: -5
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          points:
            type:
            - array
            - 'null'
            items:
              type: string
              enum:
              - u
              - delta_deg
              - steering_wheel_deg
              - r
              - v
              - beta_deg
              - rho
              - radius
              - ay
              - ax
              - l_over_r
              - handling_deg
              - omega_h
              - delta_omega
              - n_x
              - n_d
              - n_f
              - alpha1_deg
              - alpha2_deg
              - drive_force
              - wheel_lift
              - tire_outside_range
              - residual
              - stable
              - eig1_re
              - eig1_im
              - eig2_re
              - eig2_im
              - rho_ay
              - rho_delta_v
              - beta_ay
              - beta_delta_v
              - handling_ay
              - handling_lrho
            description: |-
              The point quantities the lines' columns carry, by name (`u`, `delta_deg`,
              `rho`, … as in `PointColumns`); default every one. A client that draws a few
              of the 34 has a fraction of the answer to read; each line's `limit` stays
              whole.
            maxItems: 64
            minItems: 1
          preset:
            type:
            - string
            - 'null'
            description: A preset id (`GET /v1/presets` lists them).
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
          speeds:
            oneOf:
            - $ref: '#/components/schemas/Speeds'
              description: Speeds of the constant-speed lines, m/s.
            - type: 'null'
          steer_deg:
            oneOf:
            - $ref: '#/components/schemas/SteerRange'
              description: Road-wheel steer grid of the constant-speed lines, deg.
            - type: 'null'
          steer_lines_deg:
            type:
            - array
            - 'null'
            items:
              type: number
              format: double
              maximum: 45
              minimum: 0
            description: |-
              Road-wheel steer of the constant-steer lines, deg; default every whole degree
              of the steer range.
            maxItems: 1000
          wheels:
            type:
            - boolean
            - 'null'
            description: Include per-wheel loads, slips and forces in the line columns; default false.
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      description: |-
        Body of `POST /v1/map`. Give exactly one of `setup` and `preset` (the preset
        optionally with a `patch`); every grid member defaults to the preset's grid (the
        `formula` grid for a custom set-up).
    MapResponse:
      type: object
      description: The body of a computed MAP.
      required:
      - lines
      - handling_surface
      - physical_grip
      - understeer
      - stats
      - provenance
      properties:
        handling_surface:
          $ref: '#/components/schemas/HandlingSurface'
          description: Vertices (ã_y m/s², lρ, handling_deg deg) at the grid points and triangles.
        lines:
          $ref: '#/components/schemas/Lines'
          description: Constant-speed, constant-steer and constant-ã_y lines.
        physical_grip:
          $ref: '#/components/schemas/PhysicalGrip'
          description: The physical-grip read-off (model.md section 8).
        provenance:
          $ref: '#/components/schemas/Provenance'
          description: What the MAP was computed from.
        stats:
          $ref: '#/components/schemas/MapStats'
          description: Counts of the computation.
        understeer:
          $ref: '#/components/schemas/UndersteerSummary'
          description: |-
            The small-steer behaviour over speed: the exact curvature gain at δ = 0 and
            the characteristic (understeer) or critical (oversteer) speed.
    MapStats:
      type: object
      description: Counts of the computation (of one MAP, or summed over a comparison's).
      required:
      - solves
      - failures
      - time_ms
      properties:
        failures:
          type: integer
          format: int64
          description: Requested points on a branch that could not be verified (absent).
          minimum: 0
        solves:
          type: integer
          format: int64
          description: Newton solves made (continuation, refinement, requested points).
          minimum: 0
        time_ms:
          type: number
          format: double
          description: Wall time of the computation, ms.
    ModesReport:
      type: object
      description: The eigenvalues of one linearisation.
      required:
      - eigenvalues
      - stable
      properties:
        damping_ratio:
          type:
          - number
          - 'null'
          format: double
          description: |-
            −Re λ/|λ| of the complex pair (dimensionless); null when every eigenvalue is
            real.
        eigenvalues:
          type: array
          items:
            type: array
            items:
              type: number
              format: double
          description: |-
            Each eigenvalue as [Re λ in 1/s, Im λ in rad/s], by decreasing real part, then
            decreasing imaginary part.
        natural_frequency_hz:
          type:
          - number
          - 'null'
          format: double
          description: '|λ|/2π of the complex pair, Hz; null when every eigenvalue is real.'
        stable:
          type: boolean
          description: |-
            Every real part is negative (at constant speed false at a fold, where one is
            zero).
    MuYLoad:
      type: object
      description: Peak lateral friction coefficient against load.
      required:
      - fz
      - mu_y
      properties:
        fz:
          type: array
          items:
            type: number
            format: double
          description: Vertical loads, N.
        mu_y:
          type: array
          items:
            type: number
            format: double
          description: max over α of |F_y|/F_z (pure lateral slip, dimensionless).
    NoDownforce:
      type: object
      description: The limit of the same car with no downforce, at the lowest requested speed.
      required:
      - u
      - ay
      - ay_g
      - is_bound
      properties:
        ay:
          type: number
          format: double
          description: Limit ã_y, m/s².
        ay_g:
          type: number
          format: double
          description: The same in g (9.81 m/s²).
        is_bound:
          type: boolean
          description: The limit is a lower bound (ã_y still rising at the end of the steer range).
        u:
          type: number
          format: double
          description: The speed, m/s.
    PhysicalGrip:
      type: object
      description: 'Physical grip: what all speeds reach, and the grip without aerodynamic help.'
      properties:
        no_downforce:
          oneOf:
          - $ref: '#/components/schemas/NoDownforce'
            description: '`None` when the no-downforce line could not be solved.'
          - type: 'null'
        reached_by_all:
          oneOf:
          - $ref: '#/components/schemas/ReachedByAll'
            description: '`None` when some line has no limit at all.'
          - type: 'null'
    Point:
      type: object
      description: One verified steady state (model.md section 7).
      required:
      - u
      - delta_deg
      - steering_wheel_deg
      - r
      - v
      - beta_deg
      - rho
      - ay
      - ax
      - l_over_r
      - handling_deg
      - omega_h
      - delta_omega
      - n_x
      - n_d
      - n_f
      - alpha1_deg
      - alpha2_deg
      - drive_force
      - wheel_lift
      - tire_outside_range
      - residual
      - wheels
      properties:
        alpha1_deg:
          type: number
          format: double
          description: Front apparent slip degrees(δ − (v + r a1)/u), deg.
        alpha2_deg:
          type: number
          format: double
          description: Rear apparent slip degrees(−(v − r a2)/u), deg.
        ax:
          type: number
          format: double
          description: Longitudinal acceleration −v r + a_x^p, m/s².
        ay:
          type: number
          format: double
          description: Lateral acceleration ã_y = u r, m/s².
        beta_ay:
          type:
          - number
          - 'null'
          format: double
          description: ∂β/∂ã_y at constant steering-wheel angle, rad per m/s²; null as `rho_ay`.
        beta_deg:
          type: number
          format: double
          description: Vehicle slip angle degrees(v/u), deg.
        beta_delta_v:
          type:
          - number
          - 'null'
          format: double
          description: ∂β/∂δ_v at constant ã_y, rad per rad; null as `rho_ay`.
        delta_deg:
          type: number
          format: double
          description: Reference road-wheel steer δ, deg.
        delta_omega:
          type: number
          format: double
          description: Half the right–left rear wheel speed difference Δω, rad/s.
        drive_force:
          type: number
          format: double
          description: Rear drive force F_x21 + F_x22, N.
        eig1_im:
          type:
          - number
          - 'null'
          format: double
          description: 'Im λ1, rad/s (non-zero: λ1 and λ2 are a complex pair, the car oscillates).'
        eig1_re:
          type:
          - number
          - 'null'
          format: double
          description: 'Re λ1 of the least stable constant-speed mode, 1/s (positive: it grows).'
        eig2_im:
          type:
          - number
          - 'null'
          format: double
          description: Im λ2, rad/s.
        eig2_re:
          type:
          - number
          - 'null'
          format: double
          description: Re λ2, 1/s.
        handling_ay:
          type:
          - number
          - 'null'
          format: double
          description: |-
            ∂(δ − lρ)/∂ã_y at constant lρ: the understeer gradient of the handling
            surface, rad per m/s² (positive: understeer); null as `rho_ay`.
        handling_deg:
          type: number
          format: double
          description: degrees(δ − lρ), deg.
        handling_lrho:
          type:
          - number
          - 'null'
          format: double
          description: ∂(δ − lρ)/∂(lρ) at constant ã_y (dimensionless); null as `rho_ay`.
        l_over_r:
          type: number
          format: double
          description: lρ (dimensionless).
        n_d:
          type: number
          format: double
          description: Yaw moment of the differential t2/2 (F_x22 − F_x21), N m.
        n_f:
          type: number
          format: double
          description: Yaw moment of the front lateral forces t1/2 (F_y11 sin δ11 − F_y12 sin δ12), N m.
        n_x:
          type: number
          format: double
          description: Yaw moment of the longitudinal force components N_X, N m.
        omega_h:
          type: number
          format: double
          description: Differential housing speed as a rear-wheel speed ω_h, rad/s.
        r:
          type: number
          format: double
          description: Yaw rate, rad/s.
        radius:
          type:
          - number
          - 'null'
          format: double
          description: Radius 1/ρ, m; null at ρ = 0.
        residual:
          type: number
          format: double
          description: Largest scaled residual (dimensionless, ≤ 1e-9).
        rho:
          type: number
          format: double
          description: Curvature ρ = r/u, 1/m.
        rho_ay:
          type:
          - number
          - 'null'
          format: double
          description: |-
            ∂ρ/∂ã_y at constant steering-wheel angle, 1/m per m/s² (model.md section 14);
            null at δ = 0 and at a fold.
        rho_delta_v:
          type:
          - number
          - 'null'
          format: double
          description: |-
            ∂ρ/∂δ_v at constant ã_y, 1/m per rad of steering-wheel angle; null as
            `rho_ay`.
        stability:
          oneOf:
          - $ref: '#/components/schemas/Stability'
            description: |-
              The constant-speed and housing-speed modes with their frequency and
              damping (model.md section 13): given for a line's limit and by
              `/v1/solve`, absent from the points of a line (their columns say
              `stable` and `eig*`).
          - type: 'null'
        stable:
          type:
          - boolean
          - 'null'
          description: |-
            Both constant-speed eigenvalues have a negative real part (model.md section
            13): the car holds this turn at this speed, a small disturbance dies out.
            False at a fold (a real eigenvalue is zero there); null where the modes are not
            defined (the accelerations are not determined by the state).
        steering_wheel_deg:
          type: number
          format: double
          description: Steering-wheel angle δ_v = δ/τ1, deg.
        tire_outside_range:
          type: boolean
          description: |-
            Some wheel's tyre is used outside its file's FZMIN–FZMAX, KPUMIN–KPUMAX,
            ALPMIN–ALPMAX or CAMMIN–CAMMAX (model.md section 12): the forces are
            extrapolated. Always false for the section 4 tyre.
        u:
          type: number
          format: double
          description: Forward speed, m/s.
        v:
          type: number
          format: double
          description: Lateral speed of G, m/s.
        wheel_lift:
          type: boolean
          description: Some wheel load Z_ij < 0.
        wheels:
          $ref: '#/components/schemas/Wheels'
          description: Per-wheel loads, slips and forces.
    PointColumns:
      type: object
      description: 'Points of a line, one equal-length array per quantity of a point: every one, or those the request''s `points` names.'
      properties:
        alpha1_deg:
          type: array
          items:
            type: number
            format: double
          description: Front apparent slip degrees(δ − (v + r a1)/u), deg.
        alpha2_deg:
          type: array
          items:
            type: number
            format: double
          description: Rear apparent slip degrees(−(v − r a2)/u), deg.
        ax:
          type: array
          items:
            type: number
            format: double
          description: Longitudinal acceleration −v r + a_x^p, m/s².
        ay:
          type: array
          items:
            type: number
            format: double
          description: Lateral acceleration ã_y = u r, m/s².
        beta_ay:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: ∂β/∂ã_y at constant steering-wheel angle, rad per m/s²; null as `rho_ay`.
        beta_deg:
          type: array
          items:
            type: number
            format: double
          description: Vehicle slip angle degrees(v/u), deg.
        beta_delta_v:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: ∂β/∂δ_v at constant ã_y, rad per rad; null as `rho_ay`.
        delta_deg:
          type: array
          items:
            type: number
            format: double
          description: Reference road-wheel steer δ, deg.
        delta_omega:
          type: array
          items:
            type: number
            format: double
          description: Half the right–left rear wheel speed difference Δω, rad/s.
        drive_force:
          type: array
          items:
            type: number
            format: double
          description: Rear drive force F_x21 + F_x22, N.
        eig1_im:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: 'Im λ1, rad/s (non-zero: λ1 and λ2 are a complex pair, the car oscillates).'
        eig1_re:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: 'Re λ1 of the least stable constant-speed mode, 1/s (positive: it grows).'
        eig2_im:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Im λ2, rad/s.
        eig2_re:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Re λ2, 1/s.
        handling_ay:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            ∂(δ − lρ)/∂ã_y at constant lρ: the understeer gradient of the handling
            surface, rad per m/s² (positive: understeer); null as `rho_ay`.
        handling_deg:
          type: array
          items:
            type: number
            format: double
          description: degrees(δ − lρ), deg.
        handling_lrho:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: ∂(δ − lρ)/∂(lρ) at constant ã_y (dimensionless); null as `rho_ay`.
        l_over_r:
          type: array
          items:
            type: number
            format: double
          description: lρ (dimensionless).
        n_d:
          type: array
          items:
            type: number
            format: double
          description: Yaw moment of the differential t2/2 (F_x22 − F_x21), N m.
        n_f:
          type: array
          items:
            type: number
            format: double
          description: Yaw moment of the front lateral forces t1/2 (F_y11 sin δ11 − F_y12 sin δ12), N m.
        n_x:
          type: array
          items:
            type: number
            format: double
          description: Yaw moment of the longitudinal force components N_X, N m.
        omega_h:
          type: array
          items:
            type: number
            format: double
          description: Differential housing speed as a rear-wheel speed ω_h, rad/s.
        r:
          type: array
          items:
            type: number
            format: double
          description: Yaw rate, rad/s.
        radius:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: Radius 1/ρ, m; null at ρ = 0.
        residual:
          type: array
          items:
            type: number
            format: double
          description: Largest scaled residual (dimensionless, ≤ 1e-9).
        rho:
          type: array
          items:
            type: number
            format: double
          description: Curvature ρ = r/u, 1/m.
        rho_ay:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            ∂ρ/∂ã_y at constant steering-wheel angle, 1/m per m/s² (model.md section 14);
            null at δ = 0 and at a fold.
        rho_delta_v:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            ∂ρ/∂δ_v at constant ã_y, 1/m per rad of steering-wheel angle; null as
            `rho_ay`.
        stable:
          type: array
          items:
            type:
            - boolean
            - 'null'
          description: |-
            Both constant-speed eigenvalues have a negative real part (model.md section
            13): the car holds this turn at this speed, a small disturbance dies out.
            False at a fold (a real eigenvalue is zero there); null where the modes are not
            defined (the accelerations are not determined by the state).
        steering_wheel_deg:
          type: array
          items:
            type: number
            format: double
          description: Steering-wheel angle δ_v = δ/τ1, deg.
        tire_outside_range:
          type: array
          items:
            type: boolean
          description: |-
            Some wheel's tyre is used outside its file's FZMIN–FZMAX, KPUMIN–KPUMAX,
            ALPMIN–ALPMAX or CAMMIN–CAMMAX (model.md section 12): the forces are
            extrapolated. Always false for the section 4 tyre.
        u:
          type: array
          items:
            type: number
            format: double
          description: Forward speed, m/s.
        v:
          type: array
          items:
            type: number
            format: double
          description: Lateral speed of G, m/s.
        wheel_lift:
          type: array
          items:
            type: boolean
          description: Some wheel load Z_ij < 0.
        wheels:
          oneOf:
          - $ref: '#/components/schemas/WheelColumns'
            description: Per-wheel data, present when asked for.
          - type: 'null'
    PointSensitivity:
      type: object
      description: |-
        dρ/dp and dβ/dp at one (u, δ), by field path; null with a `reason` where the point
        has none.
      required:
      - u
      - delta_deg
      properties:
        d_beta:
          type:
          - object
          - 'null'
          description: dβ/dp, rad per unit of each field (per rad for `_deg` fields).
          additionalProperties:
            type: number
            format: double
          propertyNames:
            type: string
        d_rho:
          type:
          - object
          - 'null'
          description: dρ/dp, 1/m per unit of each field (per rad for `_deg` fields).
          additionalProperties:
            type: number
            format: double
          propertyNames:
            type: string
        delta_deg:
          type: number
          format: double
          description: Road-wheel steer, deg.
        reason:
          type: string
          description: Why the derivatives are null (beyond the limit, not solved, a fold).
        u:
          type: number
          format: double
          description: Forward speed, m/s.
    PointWithProvenance:
      allOf:
      - $ref: '#/components/schemas/Point'
      - type: object
        properties:
          provenance:
            $ref: '#/components/schemas/SavedProvenance'
      description: Point, with the saved version it was computed from
    PresetDetail:
      type: object
      description: 'One preset in full: its set-up and default grid.'
      required:
      - id
      - name
      - description
      - setup
      - grid
      properties:
        description:
          type: string
          description: One line saying what the car is.
        grid:
          $ref: '#/components/schemas/Grid'
          description: The default MAP grid for this car.
        id:
          type: string
          description: Identifier.
        name:
          type: string
          description: The car's name.
        setup:
          $ref: '#/components/schemas/SetUp'
          description: The set-up, every field given.
    PresetSummary:
      type: object
      description: One entry of the preset list.
      required:
      - id
      - name
      - description
      properties:
        description:
          type: string
          description: One line saying what the car is.
        id:
          type: string
          description: Identifier (`formula`, `gp2`, …).
        name:
          type: string
          description: The car's name (the set-up's `name`).
    Progress:
      type: object
      description: Progress of a streamed computation, in constant-speed lines.
      required:
      - done
      - total
      properties:
        done:
          type: integer
          format: int64
          description: Lines finished.
          minimum: 0
        total:
          type: integer
          format: int64
          description: Lines in all.
          minimum: 0
    Provenance:
      type: object
      description: What the MAP was computed from.
      required:
      - setup
      - grid
      - longitudinal_acceleration
      - version
      properties:
        grid:
          $ref: '#/components/schemas/Grid'
          description: The grid, defaults filled in.
        longitudinal_acceleration:
          type: number
          format: double
          description: Pseudo longitudinal acceleration a_x^p, m/s².
        saved:
          $ref: '#/components/schemas/SavedRef'
          description: |-
            The saved version the set-up is (or was patched from); absent for a posted
            set-up or a preset.
        setup:
          $ref: '#/components/schemas/SetUp'
          description: The validated set-up, defaults filled in.
        version:
          type: string
          description: The gripmap version.
    PutSetupBody:
      allOf:
      - type: object
        properties:
          note:
            type:
            - string
            - 'null'
            description: Why this version (at most 2000 characters), e.g. "+2 clicks rear wing after FP2".
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          preset:
            type:
            - string
            - 'null'
            description: 'A preset id: its set-up (with `patch` merged) is what is saved.'
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
          tags:
            type:
            - array
            - 'null'
            items:
              type: string
              pattern: ^[A-Za-z0-9._:-]{1,50}$
            description: The set-up's tags from now on (each 1–50 characters of ASCII letters, digits and `-_.:`; at most 32); absent keeps them.
            maxItems: 32
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      description: |-
        Body of `PUT /v1/setups/{name}`: the set-up (exactly one of `setup` and `preset`,
        the preset optionally with a `patch`, as for `/v1/map`), an optional note and,
        optionally, the set-up's tags from this version on.
    ReachedByAll:
      type: object
      description: The largest ã_y that every constant-speed line reaches.
      required:
      - ay
      - u
      - is_bound
      properties:
        ay:
          type: number
          format: double
          description: min over speeds of the line limits, m/s².
        is_bound:
          type: boolean
          description: That line's limit is a lower bound (ã_y still rising at its end).
        u:
          type: number
          format: double
          description: The speed of that line, m/s.
    Response:
      type: object
      description: Gain and phase of one output over the frequencies.
      required:
      - gain
      - phase_deg
      properties:
        gain:
          type: array
          items:
            type: number
            format: double
          description: '|H(j2πf)| per radian of steering-wheel angle (units of the output per rad).'
        phase_deg:
          type: array
          items:
            type: number
            format: double
          description: |-
            arg H(j2πf), deg, continuous over the frequencies (0 at low frequency for a
            response in phase with the steer).
    RollStiffnesses:
      type: object
      description: Roll stiffnesses of the car, N m/rad.
      required:
      - front
      - rear
      - total
      - total_rigid_tires
      properties:
        front:
          $ref: '#/components/schemas/AxleRollStiffnesses'
          description: Front axle, N m/rad.
        rear:
          $ref: '#/components/schemas/AxleRollStiffnesses'
          description: Rear axle, N m/rad.
        total:
          type: number
          format: double
          description: k_φ = k_φ1 + k_φ2, N m/rad.
        total_rigid_tires:
          type: number
          format: double
          description: k_φ with rigid tyres, k_φ1^s + k_φ2^s, N m/rad.
    SavedProvenance:
      type: object
      description: |-
        The `provenance` of a result that has none of its own: the saved version it was
        computed from.
      required:
      - saved
      properties:
        saved:
          $ref: '#/components/schemas/SavedRef'
          description: The saved version the set-up is (or was patched from).
    SavedRef:
      type: object
      description: The saved version a result was computed from.
      required:
      - name
      - version
      - etag
      properties:
        etag:
          type: string
          description: |-
            The version's strong ETag (as `GET /v1/setups/{name}/versions/{version}`
            answers it).
        name:
          type: string
          description: The set-up's name as first saved.
        version:
          type: integer
          format: int64
          description: The version, from 1.
    SensitivityAnswer:
      type: object
      description: The answer of `/v1/sensitivity` and `gripmap sensitivity`.
      required:
      - limits
      - fields
      - points
      - stats
      properties:
        fields:
          type: array
          items:
            $ref: '#/components/schemas/FieldSensitivity'
          description: 'One entry per field, in the order asked for (default: the set-up''s order).'
        limits:
          type: array
          items:
            $ref: '#/components/schemas/SpeedLimit'
          description: The limit of each speed line, in the order of the speeds.
        points:
          type: array
          items:
            $ref: '#/components/schemas/PointSensitivity'
          description: One entry per requested point.
        stats:
          $ref: '#/components/schemas/SensitivityStats'
          description: What the computation cost.
    SensitivityAnswerWithProvenance:
      allOf:
      - $ref: '#/components/schemas/SensitivityAnswer'
      - type: object
        properties:
          provenance:
            $ref: '#/components/schemas/SavedProvenance'
      description: SensitivityAnswer, with the saved version it was computed from
    SensitivityBody:
      allOf:
      - type: object
        properties:
          fields:
            type:
            - array
            - 'null'
            items:
              type: string
            description: |-
              The set-up fields to differentiate with respect to, by path
              (`rear.roll_stiffness`, `front.tire.friction`); default: every numeric field
              of the set-up after defaults are filled (null fields skipped; a Magic Formula
              tyre has `pressure`, Pa, and `scaling.LMUX`, `scaling.LMUY`, `scaling.LKX`,
              `scaling.LKY`, not its file's raw coefficients). At most 200.
            maxItems: 200
          longitudinal_acceleration:
            type:
            - number
            - 'null'
            format: double
            description: Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
            maximum: 5
            minimum: -5
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          points:
            type:
            - array
            - 'null'
            items:
              $ref: '#/components/schemas/SensitivityPoint'
            description: Points (u, δ) at which dρ/dp and dβ/dp are wanted; at most 1000.
            maxItems: 1000
          preset:
            type:
            - string
            - 'null'
            description: A preset id.
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
          speeds:
            oneOf:
            - $ref: '#/components/schemas/Speeds'
              description: Speeds of the lines whose limits are differentiated, m/s.
            - type: 'null'
          steer_deg:
            oneOf:
            - $ref: '#/components/schemas/SteerRange'
              description: |-
                Road-wheel steer range of every line, deg (the limit is looked for up to its
                end, as in a MAP with this grid).
            - type: 'null'
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      description: |-
        Body of `POST /v1/sensitivity`. Give exactly one of `setup` and `preset` (the
        preset optionally with a `patch`); `speeds` and `steer_deg` default to the
        preset's grid (the `formula` grid for a custom set-up).
    SensitivityPoint:
      type: object
      description: A steady state on the primary branch, by speed and steer.
      required:
      - u
      - delta_deg
      properties:
        delta_deg:
          type: number
          format: double
          description: Road-wheel steer δ, deg.
          maximum: 45
          minimum: -45
        u:
          type: number
          format: double
          description: Forward speed u, m/s.
          maximum: 150
          exclusiveMinimum: 0
      additionalProperties: false
    SensitivityStats:
      type: object
      description: What a sensitivity computation cost.
      required:
      - fields
      - speeds
      - points
      - solves
      - time_ms
      properties:
        fields:
          type: integer
          description: Fields differentiated.
          minimum: 0
        points:
          type: integer
          description: Points solved.
          minimum: 0
        solves:
          type: integer
          format: int64
          description: Newton solves made (traces count one per continuation step).
          minimum: 0
        speeds:
          type: integer
          description: Speed lines traced.
          minimum: 0
        time_ms:
          type: number
          format: double
          description: Wall time of the computation, ms.
    Series:
      type: object
      description: |-
        Time histories at the output samples (model.md sections 7 and 17), one array
        per field.
      required:
      - t
      - delta_deg
      - steering_wheel_deg
      - omega_h
      - u
      - v
      - r
      - rho
      - radius
      - beta_deg
      - ay
      - ax
      - u_dot
      - v_dot
      - r_dot
      - l_over_r
      - handling_deg
      - delta_omega
      - n_x
      - n_d
      - n_f
      - alpha1_deg
      - alpha2_deg
      - drive_force
      - wheel_lift
      - tire_outside_range
      - residual
      properties:
        alpha1_deg:
          type: array
          items:
            type: number
            format: double
          description: Front apparent slip degrees(δ − (v + r a1)/u), deg.
        alpha2_deg:
          type: array
          items:
            type: number
            format: double
          description: Rear apparent slip degrees(−(v − r a2)/u), deg.
        ax:
          type: array
          items:
            type: number
            format: double
          description: Longitudinal acceleration u̇ − v r + a_x^p, m/s².
        ay:
          type: array
          items:
            type: number
            format: double
          description: Lateral acceleration of G as an accelerometer measures it, v̇ + u r, m/s².
        beta_deg:
          type: array
          items:
            type: number
            format: double
          description: degrees(v/u), deg.
        delta_deg:
          type: array
          items:
            type: number
            format: double
          description: Road-wheel steer δ (the input), deg.
        delta_omega:
          type: array
          items:
            type: number
            format: double
          description: Half the right–left rear wheel speed difference Δω, rad/s.
        drive_force:
          type: array
          items:
            type: number
            format: double
          description: Rear drive force F_x21 + F_x22, N.
        handling_deg:
          type: array
          items:
            type: number
            format: double
          description: degrees(δ − lρ), deg.
        l_over_r:
          type: array
          items:
            type: number
            format: double
          description: lρ (dimensionless).
        n_d:
          type: array
          items:
            type: number
            format: double
          description: Yaw moment of the differential t2/2 (F_x22 − F_x21), N m.
        n_f:
          type: array
          items:
            type: number
            format: double
          description: Yaw moment of the front lateral forces t1/2 (F_y11 sin δ11 − F_y12 sin δ12), N m.
        n_x:
          type: array
          items:
            type: number
            format: double
          description: Yaw moment of the longitudinal force components N_X, N m.
        omega_h:
          type: array
          items:
            type: number
            format: double
          description: Differential housing speed ω_h (the input), rad/s.
        r:
          type: array
          items:
            type: number
            format: double
          description: Yaw rate r, rad/s.
        r_dot:
          type: array
          items:
            type: number
            format: double
          description: ṙ, rad/s².
        radius:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: u/r, m; null at r = 0.
        residual:
          type: array
          items:
            type: number
            format: double
          description: Largest scaled residual of R1–R5 at the sample (dimensionless).
        rho:
          type: array
          items:
            type: number
            format: double
          description: Curvature r/u, 1/m.
        steering_wheel_deg:
          type: array
          items:
            type: number
            format: double
          description: Steering-wheel angle δ_v = δ/τ1, deg.
        t:
          type: array
          items:
            type: number
            format: double
          description: Time, s.
        tire_outside_range:
          type: array
          items:
            type: boolean
          description: Some wheel's tyre is used outside its file's ranges (model.md section 12).
        u:
          type: array
          items:
            type: number
            format: double
          description: Forward speed u, m/s.
        u_dot:
          type: array
          items:
            type: number
            format: double
          description: u̇, m/s².
        v:
          type: array
          items:
            type: number
            format: double
          description: Lateral speed of G v, m/s.
        v_dot:
          type: array
          items:
            type: number
            format: double
          description: v̇, m/s².
        wheel_lift:
          type: array
          items:
            type: boolean
          description: Some wheel load Z_ij < 0.
    SetUp:
      type: object
      description: A complete car set-up.
      required:
      - name
      - mass
      - yaw_inertia
      - cg_height
      - wheelbase
      - front_weight_fraction
      - front
      - rear
      - driveline
      properties:
        aero:
          $ref: '#/components/schemas/Aero'
          description: Aerodynamic loads.
        cg_height:
          type: number
          format: double
          description: Height h of the centre of mass G, m.
          maximum: 2
          minimum: 0.05
        driveline:
          $ref: '#/components/schemas/Driveline'
          description: Driven rear axle and differential.
        front:
          $ref: '#/components/schemas/Axle'
          description: Front axle (axle 1).
        front_weight_fraction:
          type: number
          format: double
          description: Static front axle share of the weight, a2/l (dimensionless).
          maximum: 0.8
          minimum: 0.2
        mass:
          type: number
          format: double
          description: Total mass m with driver, kg.
          maximum: 5000
          minimum: 50
        name:
          type: string
          description: Label, 1–200 characters.
          maxLength: 200
          minLength: 1
        rear:
          $ref: '#/components/schemas/Axle'
          description: Rear axle (axle 2), the driven one.
        steering:
          $ref: '#/components/schemas/Steering'
          description: Steering system.
        wheelbase:
          type: number
          format: double
          description: Wheelbase l = a1 + a2, m.
          maximum: 6
          minimum: 0.5
        yaw_inertia:
          type: number
          format: double
          description: Yaw moment of inertia J_z, kg m².
          maximum: 100000
          exclusiveMinimum: 0
      additionalProperties: false
    SetUpAnalysis:
      type: object
      description: Everything model.md section 9 lists for one set-up.
      required:
      - static_loads
      - speeds
      - roll_stiffness
      - no_roll_axis_height
      - load_transfer_coefficients
      properties:
        lateral:
          oneOf:
          - $ref: '#/components/schemas/LateralResponse'
            description: Roll and load transfer under the requested lateral force; `null` if none.
          - type: 'null'
        load_transfer_coefficients:
          $ref: '#/components/schemas/LoadTransferCoefficients'
          description: ξ_ij of ΔZ_i = ξ_i1 Y1 + ξ_i2 Y2, dimensionless.
        no_roll_axis_height:
          type: number
          format: double
          description: Height of the no-roll axis under G, q = (q1 a2 + q2 a1)/l, m.
        roll_stiffness:
          $ref: '#/components/schemas/RollStiffnesses'
          description: Roll stiffnesses, N m/rad.
        speeds:
          type: array
          items:
            $ref: '#/components/schemas/SpeedLoads'
          description: Loads and drag at each requested speed, in request order.
        static_loads:
          $ref: '#/components/schemas/AxleLoads'
          description: Static axle loads Z_1^0 = m g a2/l, Z_2^0 = m g a1/l, N.
    SetUpAnalysisWithProvenance:
      allOf:
      - $ref: '#/components/schemas/SetUpAnalysis'
      - type: object
        properties:
          provenance:
            $ref: '#/components/schemas/SavedProvenance'
      description: SetUpAnalysis, with the saved version it was computed from
    SetUpPatch:
      type: object
      description: |-
        A JSON Merge Patch (RFC 7396) of a preset's set-up, given with `preset` only, e.g.
        `{"rear": {"roll_stiffness": 120000}}`: its members replace the preset's, `null`
        removes a member (its default applies), and an object that changes
        `driveline.differential.type` replaces the differential whole.
    SetupDiff:
      type: object
      description: The answer of `POST /v1/setups/diff`.
      required:
      - a
      - b
      - changes
      properties:
        a:
          type: string
          description: 'The first set-up: its version''s address (`name@3`), or `posted`.'
        b:
          type: string
          description: The second set-up, the same way.
        changes:
          type: array
          items:
            $ref: '#/components/schemas/Change'
          description: The fields that differ, by path.
    SetupList:
      type: object
      description: One page of `GET /v1/setups`.
      required:
      - items
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/SetupSummary'
          description: The set-ups, by name regardless of case.
        next_cursor:
          type: string
          description: Pass as `cursor` for the next page; absent on the last.
    SetupSummary:
      type: object
      description: A set-up in a listing.
      required:
      - name
      - latest_version
      - tags
      - created_at
      - updated_at
      - latest_author
      properties:
        created_at:
          type: string
          description: When it was created, RFC 3339 UTC.
        latest_author:
          type: string
          description: Who saved the latest version (a token's name, `local` on an open library).
        latest_note:
          type:
          - string
          - 'null'
          description: The latest version's note, null without one.
        latest_version:
          type: integer
          format: int64
          description: Its latest version.
        name:
          type: string
          description: The name as first saved.
        tags:
          type: array
          items:
            type: string
          description: Its tags, sorted.
        updated_at:
          type: string
          description: When a version or its tags last changed, RFC 3339 UTC.
    SetupTags:
      type: object
      description: A set-up's tags.
      required:
      - name
      - tags
      properties:
        name:
          type: string
          description: The set-up.
        tags:
          type: array
          items:
            type: string
          description: Its tags after the change, sorted.
    SetupVersion:
      allOf:
      - $ref: '#/components/schemas/VersionInfo'
        description: Who, when, why.
      - type: object
        required:
        - tags
        - setup
        properties:
          setup:
            $ref: '#/components/schemas/SetUp'
            description: The set-up in canonical form (defaults filled, built-in tyres as text).
          tags:
            type: array
            items:
              type: string
            description: The set-up's current tags.
      description: A version with its set-up and the set-up's tags.
    Side:
      type: string
      description: The side of the car a tyre is evaluated on.
      enum:
      - left
      - right
    SimulateBody:
      allOf:
      - type: object
        required:
        - initial
        - manoeuvre
        - duration_s
        - output_step_s
        properties:
          duration_s:
            type: number
            format: double
            description: Simulated time, s (required).
            maximum: 3600
            minimum: 0.001
          initial:
            $ref: '#/components/schemas/InitialState'
            description: The initial steady state (required).
          longitudinal_acceleration:
            type:
            - number
            - 'null'
            format: double
            description: Pseudo longitudinal acceleration a_x^p, m/s² (the slope of section 3); default 0.
            maximum: 5
            minimum: -5
          manoeuvre:
            $ref: '#/components/schemas/Manoeuvre'
            description: The inputs over time (required).
          output_step_s:
            type: number
            format: double
            description: Output step, s (required); the end time is always a sample.
            maximum: 3600
            minimum: 0.0001
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          preset:
            type:
            - string
            - 'null'
            description: A preset id.
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          rtol:
            type:
            - number
            - 'null'
            format: double
            description: Relative tolerance of the integrator's local error; default 1e-6.
            maximum: 0.001
            minimum: 1e-10
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      description: |-
        Body of `POST /v1/simulate`: a car (exactly one of `setup` and `preset`, the
        preset optionally with a `patch`), the initial steady state, a manoeuvre, the
        duration and the output step (at most 100000 output samples).
    SimulationResult:
      type: object
      description: The answer of a simulation.
      required:
      - series
      - trajectory
      - stats
      properties:
        series:
          $ref: '#/components/schemas/Series'
          description: Time histories at the output samples.
        stats:
          $ref: '#/components/schemas/SimulationStats'
          description: Integration statistics.
        trajectory:
          $ref: '#/components/schemas/Trajectory'
          description: The path of G.
    SimulationResultWithProvenance:
      allOf:
      - $ref: '#/components/schemas/SimulationResult'
      - type: object
        properties:
          provenance:
            $ref: '#/components/schemas/SavedProvenance'
      description: SimulationResult, with the saved version it was computed from
    SimulationStats:
      type: object
      description: How the integration went.
      required:
      - steps
      - rejected_steps
      - newton_iterations
      - time_ms
      properties:
        newton_iterations:
          type: integer
          description: Newton iterations (stages, initial state and output samples).
          minimum: 0
        rejected_steps:
          type: integer
          description: Rejected steps (error too large, or a stage's Newton did not converge).
          minimum: 0
        steps:
          type: integer
          description: Accepted steps.
          minimum: 0
        time_ms:
          type: number
          format: double
          description: Wall-clock time of the simulation, ms.
    SolveBody:
      allOf:
      - type: object
        required:
        - u
        properties:
          ay:
            type:
            - number
            - 'null'
            format: double
            description: 'Lateral acceleration ã_y = u r, m/s², not 0 (negative: a right turn).'
            maximum: 100
            minimum: -100
          delta_deg:
            type:
            - number
            - 'null'
            format: double
            description: 'Road-wheel steer δ, deg (negative: a right turn).'
            maximum: 45
            minimum: -45
          longitudinal_acceleration:
            type:
            - number
            - 'null'
            format: double
            description: Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
            maximum: 5
            minimum: -5
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          preset:
            type:
            - string
            - 'null'
            description: A preset id.
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
          u:
            type: number
            format: double
            description: Forward speed, m/s (required).
            maximum: 150
            exclusiveMinimum: 0
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      - oneOf:
        - type: object
          title: '`delta_deg`'
          required:
          - delta_deg
          properties:
            ay:
              type: 'null'
            delta_deg:
              type: number
        - type: object
          title: '`ay`'
          required:
          - ay
          properties:
            ay:
              oneOf:
              - type: number
                exclusiveMaximum: 0
              - type: number
                exclusiveMinimum: 0
            delta_deg:
              type: 'null'
      description: |-
        Body of `POST /v1/solve`: a car (exactly one of `setup` and `preset`, the preset
        optionally with a `patch`), a speed, and exactly one of `delta_deg` and `ay`.
    SpeedLimit:
      type: object
      description: The limit of one speed line.
      required:
      - u
      - kind
      properties:
        ay:
          type:
          - number
          - 'null'
          format: double
          description: The limit ã_y, m/s² (null when the line has no point).
        kind:
          $ref: '#/components/schemas/LimitKind'
          description: What the limit is; the derivatives of a `none` limit are null.
        u:
          type: number
          format: double
          description: Forward speed u, m/s.
    SpeedLineOut:
      type: object
      description: A constant-speed line (a slowly increasing steer test at speed `u`).
      required:
      - u
      - end
      - limit_is_bound
      - points
      properties:
        end:
          type: string
          description: |-
            Why the primary branch ends: `fold` (the car cannot hold a larger steer),
            `range` (end of the steer grid) or `no_solution`.
        limit:
          oneOf:
          - $ref: '#/components/schemas/Point'
            description: |-
              The point of largest ã_y on the primary branch, located to 1e-4 relative;
              null only when not even straight running solves.
          - type: 'null'
        limit_is_bound:
          type: boolean
          description: 'The limit is a lower bound: ã_y was still rising where the line ended.'
        points:
          $ref: '#/components/schemas/PointColumns'
          description: The grid points reached, with the limit (and the fold) inserted in δ order.
        stability_loss:
          oneOf:
          - $ref: '#/components/schemas/StabilityLossPoint'
            description: |-
              The first steer on the primary branch where the car stops being stable at
              this speed (model.md section 13); null when the whole line is stable and does
              not end at a fold.
          - type: 'null'
        u:
          type: number
          format: double
          description: Forward speed, m/s.
    SpeedLoads:
      type: object
      description: Vertical loads and drag at one forward speed, running straight.
      required:
      - u
      - aero
      - drag
      - total
      - front_balance
      properties:
        aero:
          $ref: '#/components/schemas/AxleLoads'
          description: Aerodynamic downforce per axle Z_i^a = ζ_i u², ζ_i = ½ ρ_a S_a C_zi, N.
        aero_front_balance:
          type:
          - number
          - 'null'
          format: double
          description: |-
            Front share of the downforce alone, Z_1^a/(Z_1^a + Z_2^a), dimensionless;
            `null` when there is no downforce (u = 0 or no downforce areas).
        drag:
          type: number
          format: double
          description: Aerodynamic drag X_a = ½ ρ_a S_a C_x u², N.
        front_balance:
          type: number
          format: double
          description: Front share of the total vertical load, (Z_1^0 + Z_1^a)/(Z^0 + Z^a), dimensionless.
        total:
          $ref: '#/components/schemas/AxleLoads'
          description: Axle totals Z_i^0 + Z_i^a, N.
        u:
          type: number
          format: double
          description: Forward speed u, m/s.
    SpeedRange:
      type: object
      description: 'Evenly spaced speeds, m/s: `from`, `from + step`, … up to `to`.'
      required:
      - from
      - to
      - step
      properties:
        from:
          type: number
          format: double
          description: First speed, m/s.
          maximum: 150
          exclusiveMinimum: 0
        step:
          type: number
          format: double
          description: Speed step, m/s.
          maximum: 150
          minimum: 0.015001500150015001
        to:
          type: number
          format: double
          description: Last speed, m/s (at least `from`).
          maximum: 150
          exclusiveMinimum: 0
      additionalProperties: false
    Speeds:
      oneOf:
      - type: array
        items:
          type: number
          format: double
          maximum: 150
          exclusiveMinimum: 0
        description: Speeds in m/s, strictly increasing, each in (0, 150].
        maxItems: 10000
        minItems: 1
      - $ref: '#/components/schemas/SpeedRange'
      description: 'Forward speeds, m/s: a list, or evenly spaced values.'
    Stability:
      type: object
      description: The modes of one steady state (model.md section 13).
      properties:
        constant_speed:
          oneOf:
          - $ref: '#/components/schemas/ModesReport'
            description: With the forward speed held (states v, r); null where not defined.
          - type: 'null'
        housing_speed:
          oneOf:
          - $ref: '#/components/schemas/ModesReport'
            description: |-
              With the differential housing speed held (states u, v, r); null where not
              defined.
          - type: 'null'
    StabilityLossPoint:
      type: object
      description: Where a constant-speed line stops being stable.
      required:
      - delta_deg
      - ay
      - kind
      properties:
        ay:
          type: number
          format: double
          description: Lateral acceleration ã_y there, m/s².
        delta_deg:
          type: number
          format: double
          description: Road-wheel steer δ, deg, located to 1e-6°.
        kind:
          type: string
          description: |-
            `real` (a real eigenvalue crosses zero: at the fold, or the fold reached while
            still stable) or `oscillatory` (a complex pair crosses: the car starts to
            oscillate).
    SteerLineOut:
      type: object
      description: 'A constant-steer line: the primary-branch points at one δ across the speeds.'
      required:
      - delta_deg
      - points
      properties:
        delta_deg:
          type: number
          format: double
          description: Road-wheel steer, deg.
        points:
          $ref: '#/components/schemas/PointColumns'
          description: |-
            The primary-branch points at this δ, in increasing speed (speeds whose branch
            does not reach δ are absent).
    SteerRange:
      type: object
      description: |-
        Road-wheel steer grid of the constant-speed lines, deg: `from`, `from + step`, …
        up to `to`, with 0 ≤ `from` < `to` ≤ 45 and at most 10 000 steps.
      required:
      - from
      - to
      - step
      properties:
        from:
          type: number
          format: double
          description: First steer, deg.
          minimum: 0
          exclusiveMaximum: 45
        step:
          type: number
          format: double
          description: Steer step, deg; at least (`to` − `from`)/10000.
          maximum: 45
          minimum: 0.0045
        to:
          type: number
          format: double
          description: Last steer, deg (greater than `from`).
          maximum: 45
          exclusiveMinimum: 0
      additionalProperties: false
    Steering:
      type: object
      description: Steering system of (7.16).
      properties:
        ackermann:
          type: number
          format: double
          description: Ackermann coefficient ε1 of (7.16); 0 = parallel steer (dimensionless).
          maximum: 2
          minimum: -2
        ratio:
          type: number
          format: double
          description: 'τ1: road-wheel angle per steering-wheel angle (a 12:1 rack is 0.0833), dimensionless.'
          maximum: 1
          minimum: 0.02
      additionalProperties: false
    StepRange:
      type: object
      description: Evenly spaced values `from, from + step, …` up to and including `to`.
      required:
      - from
      - to
      - step
      properties:
        from:
          type: number
          format: double
          description: First value.
        step:
          type: number
          format: double
          description: Spacing, > 0.
        to:
          type: number
          format: double
          description: Last value (included when it lies on the grid, to within 1e-9 of a step).
      additionalProperties: false
    StreamLine:
      type: object
      description: 'One line of an NDJSON stream: exactly one member is present.'
      properties:
        error:
          oneOf:
          - $ref: '#/components/schemas/ErrorDetail'
            description: The final error, when the computation stopped (e.g. `deadline_exceeded`).
          - type: 'null'
        progress:
          oneOf:
          - $ref: '#/components/schemas/Progress'
            description: Lines finished so far (`done`) of `total`, as they finish.
          - type: 'null'
        result:
          description: |-
            The final result: the body of the plain endpoint (`/v1/map`, `/v1/compare`,
            `/v1/sweep` or `/v1/ymd`).
    SweepBody:
      allOf:
      - type: object
        required:
        - fields
        properties:
          fields:
            type: array
            items:
              $ref: '#/components/schemas/SweepField'
            description: |-
              The fields varied, one or two: every combination of their values is computed
              (at most 2000 combinations, and at most 20000 lines of combinations × speeds).
            maxItems: 2
            minItems: 1
          longitudinal_acceleration:
            type:
            - number
            - 'null'
            format: double
            description: Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
            maximum: 5
            minimum: -5
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          preset:
            type:
            - string
            - 'null'
            description: A preset id.
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
          speeds:
            oneOf:
            - $ref: '#/components/schemas/Speeds'
              description: Speeds of the limit lines, m/s.
            - type: 'null'
          steer_deg:
            oneOf:
            - $ref: '#/components/schemas/SteerRange'
              description: |-
                Road-wheel steer range of every line, deg (only its end matters: the limit
                is looked for up to it).
            - type: 'null'
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      description: |-
        Body of `POST /v1/sweep`. Give exactly one of `setup` and `preset` (the preset
        optionally with a `patch`); `speeds` and `steer_deg` default to the preset's grid
        (the `formula` grid for a custom set-up).
    SweepField:
      type: object
      description: One swept field.
      required:
      - path
      - values
      properties:
        path:
          type: string
          description: |-
            The field's path in the set-up, dot-separated JSON names
            (`rear.roll_stiffness`, `aero.front_downforce_area`, `front.tire.friction`): a
            number of the set-up (or a member left null, such as `front.camber_arm`).
          enum:
          - aero.air_density
          - aero.drag_area
          - aero.front_downforce_area
          - aero.rear_downforce_area
          - cg_height
          - driveline.differential.efficiency
          - driveline.differential.sharpness
          - driveline.rolling_radius
          - front.camber_arm
          - front.roll_center_height
          - front.roll_steer
          - front.roll_stiffness
          - front.static_camber_deg
          - front.static_toe_deg
          - front.tire.camber_grip_loss
          - front.tire.camber_slip_ratio
          - front.tire.curvature_factor
          - front.tire.friction
          - front.tire.friction_load_exponent
          - front.tire.nominal_load
          - front.tire.pressure
          - front.tire.scaling.LCX
          - front.tire.scaling.LCY
          - front.tire.scaling.LEX
          - front.tire.scaling.LEY
          - front.tire.scaling.LFZO
          - front.tire.scaling.LHX
          - front.tire.scaling.LHY
          - front.tire.scaling.LKX
          - front.tire.scaling.LKY
          - front.tire.scaling.LKYC
          - front.tire.scaling.LKZC
          - front.tire.scaling.LMP
          - front.tire.scaling.LMUX
          - front.tire.scaling.LMUY
          - front.tire.scaling.LMX
          - front.tire.scaling.LMY
          - front.tire.scaling.LRES
          - front.tire.scaling.LS
          - front.tire.scaling.LTR
          - front.tire.scaling.LVMX
          - front.tire.scaling.LVX
          - front.tire.scaling.LVY
          - front.tire.scaling.LVYKA
          - front.tire.scaling.LXAL
          - front.tire.scaling.LYKA
          - front.tire.shape_factor
          - front.tire.slip_stiffness
          - front.tire.stiffness_peak_load_ratio
          - front.tire_radial_stiffness
          - front.track
          - front_weight_fraction
          - mass
          - rear.camber_arm
          - rear.roll_center_height
          - rear.roll_steer
          - rear.roll_stiffness
          - rear.static_camber_deg
          - rear.static_toe_deg
          - rear.tire.camber_grip_loss
          - rear.tire.camber_slip_ratio
          - rear.tire.curvature_factor
          - rear.tire.friction
          - rear.tire.friction_load_exponent
          - rear.tire.nominal_load
          - rear.tire.pressure
          - rear.tire.scaling.LCX
          - rear.tire.scaling.LCY
          - rear.tire.scaling.LEX
          - rear.tire.scaling.LEY
          - rear.tire.scaling.LFZO
          - rear.tire.scaling.LHX
          - rear.tire.scaling.LHY
          - rear.tire.scaling.LKX
          - rear.tire.scaling.LKY
          - rear.tire.scaling.LKYC
          - rear.tire.scaling.LKZC
          - rear.tire.scaling.LMP
          - rear.tire.scaling.LMUX
          - rear.tire.scaling.LMUY
          - rear.tire.scaling.LMX
          - rear.tire.scaling.LMY
          - rear.tire.scaling.LRES
          - rear.tire.scaling.LS
          - rear.tire.scaling.LTR
          - rear.tire.scaling.LVMX
          - rear.tire.scaling.LVX
          - rear.tire.scaling.LVY
          - rear.tire.scaling.LVYKA
          - rear.tire.scaling.LXAL
          - rear.tire.scaling.LYKA
          - rear.tire.shape_factor
          - rear.tire.slip_stiffness
          - rear.tire.stiffness_peak_load_ratio
          - rear.tire_radial_stiffness
          - rear.track
          - steering.ackermann
          - steering.ratio
          - wheelbase
          - yaw_inertia
        values:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          description: The values to try, in the field's unit (1 to 2000).
          maxItems: 2000
          minItems: 1
      additionalProperties: false
    SweepResponse:
      type: object
      description: The answer of `/v1/sweep`.
      required:
      - fields
      - speeds
      - results
      - stats
      properties:
        fields:
          type: array
          items:
            $ref: '#/components/schemas/SweptField'
          description: The swept fields, in the request's order.
        provenance:
          $ref: '#/components/schemas/SavedProvenance'
          description: The saved version swept (absent for a posted set-up or a preset).
        results:
          type: array
          items:
            $ref: '#/components/schemas/SweepResult'
          description: One per combination of values, the first field's values outermost.
        speeds:
          type: array
          items:
            type: number
            format: double
          description: Speeds of the lines, m/s; each result has one value per speed.
        stats:
          $ref: '#/components/schemas/SweepStats'
          description: Counts and time.
    SweepResult:
      type: object
      description: The lines of one combination of values.
      required:
      - values
      properties:
        errors:
          type: array
          items:
            $ref: '#/components/schemas/FieldError'
          description: The rules this combination's set-up breaks (it was not computed).
        kinds:
          type: array
          items:
            $ref: '#/components/schemas/LimitKind'
          description: |-
            Per speed: what the limit is (`maximum`, `fold`, `range`: a lower bound,
            `none`); absent as `limits`.
        limits:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            Per speed: the line's limit ã_y, m/s² (model.md section 9; 0 when straight
            running is the limit, kind `none`), null when the line has no solution; absent
            when the combination's set-up is invalid.
        stability_loss_ay:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: 'Per speed: ã_y at the stability loss, m/s²; absent as `limits`.'
        stability_loss_delta_deg:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            Per speed: the steer where the car stops being stable, deg (model.md section
            13), null where the whole line is stable; absent as `limits`.
        values:
          type: array
          items:
            type: number
            format: double
          description: One value per field.
    SweepStats:
      type: object
      description: Counts of a sweep.
      required:
      - combinations
      - lines
      - solves
      - time_ms
      properties:
        combinations:
          type: integer
          description: Combinations of values.
          minimum: 0
        lines:
          type: integer
          description: Limit lines computed (valid combinations × speeds).
          minimum: 0
        solves:
          type: integer
          format: int64
          description: Newton solves made.
          minimum: 0
        time_ms:
          type: number
          format: double
          description: Wall time of the computation, ms.
    SweptField:
      type: object
      description: A swept field.
      required:
      - path
      - values
      properties:
        path:
          type: string
          description: Its path in the set-up.
        values:
          type: array
          items:
            type: number
            format: double
          description: Its values, in its unit.
    TagsBody:
      type: object
      description: |-
        Body of `POST /v1/setups/{name}/tags`: tags to add and to remove (a tag in both is
        removed).
      properties:
        add:
          type: array
          items:
            type: string
            pattern: ^[A-Za-z0-9._:-]{1,50}$
          description: Tags to add (each 1–50 characters of ASCII letters, digits and `-_.:`).
        remove:
          type: array
          items:
            type: string
            pattern: ^[A-Za-z0-9._:-]{1,50}$
          description: Tags to remove (each 1–50 characters of ASCII letters, digits and `-_.:`).
      additionalProperties: false
    TheoreticalSlipTag:
      type: string
      description: 'The `model` tag of a theoretical-slip tyre (optional: it is the default).'
      enum:
      - theoretical_slip
    Tire:
      oneOf:
      - $ref: '#/components/schemas/TireParams'
        description: The section 4 tyre on the theoretical slip.
      - $ref: '#/components/schemas/MagicFormulaTire'
        description: A Magic Formula 6.1 / 6.2 tyre read from a `.tir` file.
      description: |-
        An axle's tyre, tagged by `model` (model.md section 12). JSON: the theoretical-slip
        tyre's members (with `"model": "theoretical_slip"` or no `model`), or a
        `"model": "magic_formula"` object.
    TireCurves:
      type: object
      description: Every curve of a tyre.
      required:
      - fy_alpha
      - fx_kappa
      - ellipse
      - mu_y_load
      properties:
        ellipse:
          type: array
          items:
            $ref: '#/components/schemas/Ellipse'
          description: Combined-slip envelope, one per load.
        fx_kappa:
          type: array
          items:
            $ref: '#/components/schemas/FxKappa'
          description: F_x(κ), one per load.
        fy_alpha:
          type: array
          items:
            $ref: '#/components/schemas/FyAlpha'
          description: F_y(α), one per load.
        mu_y_load:
          $ref: '#/components/schemas/MuYLoad'
          description: μ_y against load.
    TireDetail:
      allOf:
      - $ref: '#/components/schemas/TireSummary'
        description: Its summary.
      - type: object
        required:
        - attribution
        - tir
        properties:
          attribution:
            type: string
            description: Where the file comes from and under which licence.
          tir:
            type: string
            description: The `.tir` file's text.
      description: One built-in tyre in full.
    TireParams:
      type: object
      description: 'Parameters of the v1 tyre: a Magic Formula on the theoretical slip (model.md section 4).'
      required:
      - nominal_load
      - friction
      - slip_stiffness
      properties:
        camber_grip_loss:
          type: number
          format: double
          description: Loss of peak force per rad² of camber, μ_γ (1/rad²).
          maximum: 30
          minimum: 0
        camber_slip_ratio:
          type: number
          format: double
          description: Equivalent lateral slip per radian of camber, s_γ (1/rad).
          maximum: 1
          minimum: 0
        curvature_factor:
          type: number
          format: double
          description: Magic Formula curvature factor E (dimensionless, < 1).
          minimum: -10
          exclusiveMaximum: 1
        friction:
          type: number
          format: double
          description: Peak friction coefficient μ_0 at Z_0 (dimensionless).
          maximum: 3
          minimum: 0.1
        friction_load_exponent:
          type: number
          format: double
          description: Load exponent p_μ of the friction, μ ∝ (Z/Z_0)^p_μ (dimensionless).
          maximum: 0.5
          minimum: -1
        model:
          oneOf:
          - $ref: '#/components/schemas/TheoreticalSlipTag'
            description: '`theoretical_slip`, or absent: this tyre is the default.'
          - type: 'null'
        nominal_load:
          type: number
          format: double
          description: Reference load Z_0, N.
          maximum: 100000
          exclusiveMinimum: 0
        shape_factor:
          type: number
          format: double
          description: Magic Formula shape factor C (dimensionless).
          maximum: 2
          minimum: 1
        slip_stiffness:
          type: number
          format: double
          description: Slip stiffness K_0 = dF/dσ at σ = 0 and Z = Z_0, N (per unit slip).
          maximum: 10000000
          exclusiveMinimum: 0
        stiffness_peak_load_ratio:
          type: number
          format: double
          description: Load of peak slip stiffness divided by Z_0, q_K (dimensionless).
          maximum: 20
          minimum: 0.5
      additionalProperties: false
    TireSummary:
      type: object
      description: One built-in tyre of the list.
      required:
      - id
      - name
      - fittyp
      - fnomin
      - side
      properties:
        fittyp:
          type: integer
          format: int32
          description: FITTYP (61 or 62).
          minimum: 0
        fnomin:
          type: number
          format: double
          description: FNOMIN, N.
        id:
          type: string
          description: Identifier, for `tir_id`.
        name:
          type: string
          description: Display name.
        side:
          type: string
          description: 'TYRESIDE: `left`, `right` or `symmetric`.'
    Trajectory:
      type: object
      description: |-
        The path of G from ψ = X = Y = 0, by the trapezoidal rule on the output samples
        (model.md section 10).
      required:
      - x
      - y
      - psi_deg
      properties:
        psi_deg:
          type: array
          items:
            type: number
            format: double
          description: Heading ψ, deg.
        x:
          type: array
          items:
            type: number
            format: double
          description: X, m (the initial heading).
        y:
          type: array
          items:
            type: number
            format: double
          description: Y, m (to the left).
    TrimMaximum:
      type: object
      description: |-
        The largest trimmed lateral acceleration: the limit of the MAP's constant-speed
        line at the diagram's speed (model.md section 8), from δ = 0 to the end of the
        steer range in each turn direction it covers.
      required:
      - ay
      - ay_g
      - beta_deg
      - delta_deg
      - limit_is_bound
      - end
      properties:
        ay:
          type: number
          format: double
          description: |-
            ã_y, m/s² (the larger in magnitude of the turn directions covered; the left
            turn when they are equal to 1e-9).
        ay_g:
          type: number
          format: double
          description: ã_y/g (dimensionless).
        beta_deg:
          type: number
          format: double
          description: Vehicle slip angle there, deg.
        delta_deg:
          type: number
          format: double
          description: Road-wheel steer there, deg.
        end:
          type: string
          description: 'Why that constant-speed line ends: `fold`, `range` or `no_solution`.'
        limit_is_bound:
          type: boolean
          description: 'The limit is a lower bound: ã_y was still rising at the end of the steer range.'
    UndersteerSummary:
      type: object
      description: The small-steer behaviour over speed.
      required:
      - search
      - wheelbase
      - curvature_gain
      properties:
        characteristic_speed:
          type:
          - number
          - 'null'
          format: double
          description: |-
            Lowest speed where the curvature gain dρ/dδ at δ = 0 has fallen to half its
            kinematic value 1/l (an understeering car: above it, the same steer gives less
            than half the curvature it gives when parking), m/s; null when it does not
            within `search_to`.
        critical_speed:
          type:
          - number
          - 'null'
          format: double
          description: |-
            Lowest speed where that gain becomes infinite (an oversteering car: straight
            running is unstable above it), m/s; null when it does not within `search_to`.
        curvature_gain:
          type: array
          items:
            type:
            - number
            - 'null'
            format: double
          description: |-
            dρ/dδ at δ = 0 at each requested speed (exact, implicit-function theorem),
            1/(m rad) of road-wheel steer; null where straight running does not solve or
            the gain is infinite. It is the derivative at δ = 0: with a limited-slip
            differential of large `sharpness` χ it holds only while χ Δω ≪ 1 (steers of
            hundredths of a degree for χ = 1000 s).
        search:
          type: array
          items:
            type: number
            format: double
          description: |-
            The speeds searched, from and to, m/s (the model has no power limit, so a
            speed above the car's top speed is still the model's answer).
        wheelbase:
          type: number
          format: double
          description: The wheelbase l, m (the kinematic gain is 1/l).
    VersionInfo:
      type: object
      description: One version of a set-up, without the set-up.
      required:
      - name
      - version
      - etag
      - author
      - saved_at
      properties:
        author:
          type: string
          description: Who saved it (the token's name; `local` on an open library).
        etag:
          type: string
          description: |-
            Its strong ETag (also the `ETag` header): send it as `If-Match` to save the
            next version.
        name:
          type: string
          description: The set-up's name as first saved.
        note:
          type: string
          description: Why, as given.
        saved_at:
          type: string
          description: When, RFC 3339 UTC.
        version:
          type: integer
          format: int64
          description: The version, from 1.
    VersionList:
      type: object
      description: The versions of a set-up.
      required:
      - name
      - versions
      properties:
        name:
          type: string
          description: The set-up.
        versions:
          type: array
          items:
            $ref: '#/components/schemas/VersionInfo'
          description: Every version, oldest first.
    Wheel:
      type: object
      description: One wheel of a solved point.
      required:
      - z
      - gamma_deg
      - delta_deg
      - sigma_x
      - sigma_y
      - fx
      - fy
      properties:
        delta_deg:
          type: number
          format: double
          description: Steer δ_ij, deg.
        fx:
          type: number
          format: double
          description: Longitudinal force in the wheel frame, N.
        fy:
          type: number
          format: double
          description: Lateral force in the wheel frame, N.
        gamma_deg:
          type: number
          format: double
          description: Camber γ_ij, deg.
        sigma_x:
          type: number
          format: double
          description: Theoretical longitudinal slip σ_x (dimensionless).
        sigma_y:
          type: number
          format: double
          description: Theoretical lateral slip σ_y (dimensionless).
        z:
          type: number
          format: double
          description: 'Vertical load Z_ij, N (negative: lifted off).'
    WheelColumn:
      type: object
      description: One wheel's fields as columns; units as in [`Wheel`].
      required:
      - z
      - gamma_deg
      - delta_deg
      - sigma_x
      - sigma_y
      - fx
      - fy
      properties:
        delta_deg:
          type: array
          items:
            type: number
            format: double
          description: δ_ij, deg.
        fx:
          type: array
          items:
            type: number
            format: double
          description: F_x, N.
        fy:
          type: array
          items:
            type: number
            format: double
          description: F_y, N.
        gamma_deg:
          type: array
          items:
            type: number
            format: double
          description: γ, deg.
        sigma_x:
          type: array
          items:
            type: number
            format: double
          description: σ_x.
        sigma_y:
          type: array
          items:
            type: number
            format: double
          description: σ_y.
        z:
          type: array
          items:
            type: number
            format: double
          description: Z, N.
    WheelColumns:
      type: object
      description: 'Per-wheel columns: one [`WheelColumn`] per wheel.'
      required:
      - fl
      - fr
      - rl
      - rr
      properties:
        fl:
          $ref: '#/components/schemas/WheelColumn'
          description: Wheel 11.
        fr:
          $ref: '#/components/schemas/WheelColumn'
          description: Wheel 12.
        rl:
          $ref: '#/components/schemas/WheelColumn'
          description: Wheel 21.
        rr:
          $ref: '#/components/schemas/WheelColumn'
          description: Wheel 22.
    Wheels:
      type: object
      description: 'The four wheels: front left, front right, rear left, rear right (11, 12, 21, 22).'
      required:
      - fl
      - fr
      - rl
      - rr
      properties:
        fl:
          $ref: '#/components/schemas/Wheel'
          description: Wheel 11.
        fr:
          $ref: '#/components/schemas/Wheel'
          description: Wheel 12.
        rl:
          $ref: '#/components/schemas/Wheel'
          description: Wheel 21.
        rr:
          $ref: '#/components/schemas/Wheel'
          description: Wheel 22.
    YmdBetaLine:
      type: object
      description: A constant-β line as reported.
      required:
      - beta_deg
      - end
      - points
      properties:
        beta_deg:
          type: number
          format: double
          description: Vehicle slip angle β, deg.
        end:
          type: string
          description: |-
            `range` (every grid δ reached) or `no_solution` (continuation failed: the
            δ = 0 point, or a step along δ, that side of the line ending there).
        points:
          $ref: '#/components/schemas/YmdPointColumns'
          description: The grid points reached, in increasing δ.
    YmdBody:
      allOf:
      - type: object
        required:
        - u
        properties:
          beta_deg:
            oneOf:
            - $ref: '#/components/schemas/AngleRange'
              description: Vehicle slip angle grid β, deg (v = u·radians(β)); default −8…8 step 1.
            - type: 'null'
          longitudinal_acceleration:
            type:
            - number
            - 'null'
            format: double
            description: Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
            maximum: 5
            minimum: -5
          patch:
            oneOf:
            - $ref: '#/components/schemas/SetUpPatch'
              description: 'With `preset` or `saved` only: a JSON Merge Patch of that set-up.'
            - type: 'null'
          preset:
            type:
            - string
            - 'null'
            description: A preset id.
            enum:
            - formula
            - gp2
            - fsae
            - road
            - formula-mf
            - gp2-mf
            - fsae-mf
            - null
          saved:
            type:
            - string
            - 'null'
            description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
            pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
          setup:
            oneOf:
            - $ref: '#/components/schemas/SetUp'
              description: A complete set-up.
            - type: 'null'
          steer_deg:
            oneOf:
            - $ref: '#/components/schemas/AngleRange'
              description: Road-wheel steer grid δ, deg; default −10…10 step 1.
            - type: 'null'
          u:
            type: number
            format: double
            description: Forward speed u, m/s (required).
            maximum: 150
            exclusiveMinimum: 0
          wheels:
            type:
            - boolean
            - 'null'
            description: Include per-wheel loads, slips and forces in the columns; default false.
        additionalProperties: false
      - oneOf:
        - type: object
          title: a set-up
          required:
          - setup
          properties:
            patch:
              type: 'null'
            preset:
              type: 'null'
            saved:
              type: 'null'
            setup:
              $ref: '#/components/schemas/SetUp'
        - type: object
          title: a preset
          required:
          - preset
          properties:
            preset:
              type: string
              enum:
              - formula
              - gp2
              - fsae
              - road
              - formula-mf
              - gp2-mf
              - fsae-mf
            saved:
              type: 'null'
            setup:
              type: 'null'
        - type: object
          title: a saved set-up
          required:
          - saved
          properties:
            preset:
              type: 'null'
            saved:
              type: string
              description: 'A saved version of the set-up library: `name@3`, or `name` for its latest (with tokens in the library, the request needs a bearer token of role `read`).'
              pattern: ^[A-Za-z0-9._ -]{1,100}(@[1-9][0-9]{0,17})?$
            setup:
              type: 'null'
      description: |-
        Body of `POST /v1/ymd`: a car (exactly one of `setup` and `preset`, the preset
        optionally with a `patch`), the speed and the two grids (each with a default). The diagram has
        (β values) × (δ values) points, at most the server's solve budget.
    YmdPointColumns:
      allOf:
      - $ref: '#/components/schemas/PointColumns'
        description: The section 7 columns.
      - type: object
        required:
        - ay_g
        - yaw_moment
        - cn
        properties:
          ay_g:
            type: array
            items:
              type: number
              format: double
            description: ã_y/g (dimensionless; g = 9.81 m/s²).
          cn:
            type: array
            items:
              type: number
              format: double
            description: Yaw moment coefficient C_N = N/(m g l) (dimensionless).
          yaw_moment:
            type: array
            items:
              type: number
              format: double
            description: 'Yaw moment N = J_z ṙ, N m (positive: counter-clockwise seen from above).'
      description: |-
        Points of the yaw moment diagram as columns: every column of a MAP line's points
        (model.md section 7; `beta_deg` and `delta_deg` are the grid's, the modes and
        gradients of a steady state are null) and the diagram's own.
    YmdProvenance:
      type: object
      description: What a yaw moment diagram was computed from.
      required:
      - setup
      - beta_deg
      - steer_deg
      - longitudinal_acceleration
      - version
      properties:
        beta_deg:
          $ref: '#/components/schemas/StepRange'
          description: The vehicle slip angle grid, deg.
        longitudinal_acceleration:
          type: number
          format: double
          description: Pseudo longitudinal acceleration a_x^p, m/s².
        saved:
          $ref: '#/components/schemas/SavedRef'
          description: |-
            The saved version the set-up is (or was patched from); absent for a posted
            set-up or a preset.
        setup:
          $ref: '#/components/schemas/SetUp'
          description: The validated set-up, defaults filled in.
        steer_deg:
          $ref: '#/components/schemas/StepRange'
          description: The road-wheel steer grid, deg.
        version:
          type: string
          description: The gripmap version.
    YmdResponse:
      allOf:
      - allOf:
        - type: object
          description: The yaw moment diagram as reported (model.md section 16).
          required:
          - u
          - constant_beta
          - constant_steer
          - trim
          - stats
          properties:
            constant_beta:
              type: array
              items:
                $ref: '#/components/schemas/YmdBetaLine'
              description: One line per grid β, in increasing β.
            constant_steer:
              type: array
              items:
                $ref: '#/components/schemas/YmdSteerLine'
              description: One line per grid δ, in increasing δ.
            max_ay:
              oneOf:
              - $ref: '#/components/schemas/GridMaximum'
                description: The grid point of largest |ã_y|; null when no point was solved.
              - type: 'null'
            max_trim_ay:
              oneOf:
              - $ref: '#/components/schemas/TrimMaximum'
                description: |-
                  The largest trimmed ã_y: the MAP's limit at this speed over the steer range;
                  null when there is none.
              - type: 'null'
            stats:
              $ref: '#/components/schemas/MapStats'
              description: Counts of the computation.
            trim:
              $ref: '#/components/schemas/YmdTrimColumns'
              description: |-
                The trim points (N = 0) on the constant-δ lines within the β range, located
                exactly: the steady states of model.md section 3 at (u, δ), by δ then β.
            u:
              type: number
              format: double
              description: Forward speed, m/s.
        - type: object
          description: The diagram.
      - type: object
        required:
        - provenance
        properties:
          provenance:
            $ref: '#/components/schemas/YmdProvenance'
            description: What the diagram was computed from.
      description: The body of a computed yaw moment diagram.
    YmdSteerLine:
      type: object
      description: A constant-δ line as reported.
      required:
      - delta_deg
      - points
      properties:
        delta_deg:
          type: number
          format: double
          description: Road-wheel steer δ, deg.
        points:
          $ref: '#/components/schemas/YmdPointColumns'
          description: The grid points at this δ, in increasing β.
    YmdTrimColumns:
      allOf:
      - $ref: '#/components/schemas/PointColumns'
        description: The section 7 columns.
      - type: object
        required:
        - ay_g
        - dn_dbeta
        - dn_ddelta
        properties:
          ay_g:
            type: array
            items:
              type: number
              format: double
            description: ã_y/g (dimensionless).
          dn_dbeta:
            type: array
            items:
              type:
              - number
              - 'null'
              format: double
            description: |-
              Stability derivative ∂N/∂β at constant δ, N m per rad, exact (total: r, ω_h,
              Δω, N_X and ṙ re-solved); null where not defined.
          dn_ddelta:
            type: array
            items:
              type:
              - number
              - 'null'
              format: double
            description: |-
              Control derivative ∂N/∂δ at constant β (road-wheel δ), N m per rad, exact;
              null where not defined.
      description: |-
        The trim points as columns: the columns of a MAP line's points (they are steady
        states, with their modes and gradients) and the diagram's derivatives.
tags:
- name: maps
  description: MAPs, comparisons and single steady states
- name: presets
  description: The built-in cars
- name: analysis
  description: Closed-form set-up analysis and telemetry channels
- name: service
  description: Health of the service
- name: library
  description: Saved, versioned set-ups (bearer tokens once any exist)
